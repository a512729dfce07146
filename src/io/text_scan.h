#pragma once
// Internal to src/io: the pieces every text reader shares. A file is read whole into
// memory and scanned in place: lines are views into that buffer and numbers are
// parsed with std::from_chars, so reading allocates nothing per line.
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "dlfl/errors.h"
#include "dlfl/memory.h"

namespace topmod::io_detail {

// "NAME:LINE: what" (or "NAME: what" for line 0).
[[noreturn]] void fail(const std::string& name, uint64_t line, const std::string& what);
std::string located(const std::string& name, uint64_t line, const std::string& what);

// A token for an error message: quoted, cut to 40 characters, unprintable bytes as \xNN.
std::string quote(std::string_view token);

// Checks that `text` is 8-bit text (ASCII or UTF-8) and returns it without a UTF-8
// byte order mark. UTF-16/UTF-32 and binary data (NUL bytes) are refused naming the file.
std::string_view checked_text(std::string_view text, const std::string& name, const char* format);

// Splits text into lines. The terminator is "\n" (a "\r" before it is dropped);
// a file with no "\n" but with "\r" (old Mac text) is split at "\r". The last line
// needs no terminator.
class LineReader {
 public:
  explicit LineReader(std::string_view text)
      : p_(text.data()),
        end_(text.data() + text.size()),
        sep_(std::memchr(text.data(), '\n', text.size()) == nullptr ? '\r' : '\n') {}
  bool next(std::string_view& line) {
    if (p_ >= end_) return false;
    const char* eol = static_cast<const char*>(std::memchr(p_, sep_, size_t(end_ - p_)));
    const char* stop = eol ? eol : end_;
    const char* last = stop;
    if (last > p_ && last[-1] == '\r') --last;
    line = std::string_view(p_, size_t(last - p_));
    p_ = eol ? eol + 1 : end_;
    ++line_;
    return true;
  }
  uint64_t line_number() const { return line_; }  // of the line last returned, from 1
  // The bytes not yet returned.
  size_t remaining() const { return size_t(end_ - p_); }

 private:
  const char* p_;
  const char* end_;
  char sep_;
  uint64_t line_ = 0;
};

inline constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

inline bool is_digit(char c) { return unsigned(c - '0') <= 9; }

// The digit code below reads and writes text as 64-bit words, first character in the
// lowest byte.
static_assert(std::endian::native == std::endian::little, "src/io's digit code assumes a little-endian machine");

// ' ', '\t', '\r', '\f', '\v' (one compare and one bit test).
inline bool is_blank(char c) {
  constexpr uint64_t kBlanks = (uint64_t(1) << ' ') | (1u << '\t') | (1u << '\r') | (1u << '\f') | (1u << '\v');
  return static_cast<unsigned char>(c) <= ' ' && ((kBlanks >> static_cast<unsigned char>(c)) & 1);
}

inline constexpr uint64_t kPow10Int[9] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

// Reads the run of decimal digits at q (stopping at the first other byte or at end):
// m = m * 10^n + the run's value, digits += n, and returns the end of the run. m is
// exact while digits <= 19 (beyond, it wraps: callers check `digits`). Eight bytes at
// a time: which of them are digits from one mask (a byte xor '0' is a digit's value
// when it and it + 6 have no high nibble; a carry out of a non-digit byte can only
// spoil the bytes after it), their value by combining neighbours in the register (10
// b[i] + b[i+1] in 16-bit lanes, then 100 p + p' in 32-bit lanes, then 10^4 q + q').
// So a number costs no branch per digit.
[[gnu::always_inline]] inline const char* scan_digits(const char* q, const char* end, uint64_t& m, int& digits) {
  while (end - q >= 8) {
    uint64_t x;
    std::memcpy(&x, q, 8);
    const uint64_t t = x ^ 0x3030303030303030ull;
    const uint64_t other = (t | (t + 0x0606060606060606ull)) & 0xF0F0F0F0F0F0F0F0ull;
    const int n = other ? __builtin_ctzll(other) >> 3 : 8;
    if (n == 0) return q;
    uint64_t v = t << (8 * (8 - n));  // the n digits last, zeros before them
    v = ((v * 10) + (v >> 8)) & 0x00FF00FF00FF00FFull;
    v = ((v * 100) + (v >> 16)) & 0x0000FFFF0000FFFFull;
    v = ((v * 10000) + (v >> 32)) & 0xFFFFFFFFull;
    m = m * kPow10Int[n] + v;
    digits += n;
    q += n;
    if (n < 8) return q;
  }
  for (; q < end && unsigned(*q - '0') <= 9; ++q, ++digits) m = m * 10 + unsigned(*q - '0');
  return q;
}

// A cursor over one line.
struct Scanner {
  const char* p;
  const char* end;
  explicit Scanner(std::string_view s) : p(s.data()), end(s.data() + s.size()) {}

  void skip_blanks() {
    while (p < end && is_blank(*p)) ++p;
  }
  // Blanks and commas (TopMod's own OBJ files separate coordinates with commas).
  void skip_separators() {
    while (p < end && (is_blank(*p) || *p == ',')) ++p;
  }
  bool at_end() const { return p >= end; }
  // At the end, or at a comment that runs to the end of the line.
  bool at_end_or_comment() const { return p >= end || *p == '#'; }
  std::string_view word() {
    const char* b = p;
    while (p < end && !is_blank(*p)) ++p;
    return std::string_view(b, size_t(p - b));
  }
  std::string_view rest_trimmed() {
    skip_blanks();
    const char* e = end;
    while (e > p && is_blank(e[-1])) --e;
    return std::string_view(p, size_t(e - p));
  }
  // The text of the token at the cursor (for messages).
  std::string_view token_here(char extra_sep = ' ') const {
    const char* e = p;
    while (e < end && !is_blank(*e) && *e != extra_sep) ++e;
    return std::string_view(p, size_t(e - p));
  }

  // A decimal floating-point number (an optional '+' is allowed). False when the
  // text at the cursor is not a number; the cursor then stays put.
  bool number(double& out) {
    const char* q = p;
    if (fast_decimal(q, end, out)) {
      p = q;
      return true;
    }
    return slow_number(out);
  }
  // A decimal integer with an optional sign. A value too large for int64 becomes
  // INT64_MAX / INT64_MIN, so that range checks report it.
  bool integer(int64_t& out) {
    const char* q = p;
    bool negative = false;
    if (q < end && (*q == '-' || *q == '+')) negative = *q++ == '-';
    if (q >= end || unsigned(*q - '0') > 9) return false;
    uint64_t v = 0;
    bool overflow = false;
    for (; q < end && unsigned(*q - '0') <= 9; ++q) {
      if (v > (uint64_t(INT64_MAX) - 9) / 10)
        overflow = true;
      else
        v = v * 10 + unsigned(*q - '0');
    }
    out = overflow ? (negative ? INT64_MIN : INT64_MAX) : (negative ? -int64_t(v) : int64_t(v));
    p = q;
    return true;
  }
  bool slow_number(double& out);
  // The common short decimals ("-0.25", "1.5e3") at memory speed: up to 19 digits
  // with a power of ten within 1e+-22 is exact as one IEEE multiply or divide of two
  // exactly representable numbers (Clinger 1990). Anything else: false.
  static inline bool fast_decimal(const char*& cursor, const char* end, double& out);
  // True when the cursor is at a token boundary (end, blank, or `extra` if given).
  bool at_boundary(char extra = 0, char extra2 = 0) const {
    return p >= end || is_blank(*p) || (extra && *p == extra) || (extra2 && *p == extra2) || *p == '#';
  }
};

[[gnu::always_inline]] inline bool Scanner::fast_decimal(const char*& cursor, const char* end, double& out) {
  const char* q = cursor;
  bool negative = false;
  if (q < end && (*q == '-' || *q == '+')) negative = *q++ == '-';
  uint64_t m = 0;
  int digits = 0, fraction = 0;
  if (end - q >= 2 && is_digit(q[0]) && !is_digit(q[1])) {
    // One digit before the point (or alone), as in most coordinates.
    m = unsigned(*q++ - '0');
    digits = 1;
  } else {
    q = scan_digits(q, end, m, digits);
  }
  if (q < end && *q == '.') {
    const int before = digits;
    q = scan_digits(q + 1, end, m, digits);
    fraction = digits - before;
  }
  if (digits == 0 || digits > 19) return false;
  int exponent = 0;
  if (q < end && (*q | 0x20) == 'e') {
    const char* r = q + 1;
    bool eneg = false;
    if (r < end && (*r == '-' || *r == '+')) eneg = *r++ == '-';
    if (r >= end || !is_digit(*r)) return false;
    for (; r < end && is_digit(*r); ++r)
      if (exponent < 10000) exponent = exponent * 10 + (*r - '0');
    if (eneg) exponent = -exponent;
    q = r;
  }
  const int e10 = exponent - fraction;
  if (m > (uint64_t(1) << 53) || e10 < -22 || e10 > 22) return false;
  double v = double(m);
  v = e10 < 0 ? v / kPow10[-e10] : v * kPow10[e10];
  out = negative ? -v : v;
  cursor = q;
  return true;
}

// The shortest text that parses back to exactly the same double, in the notation
// std::to_chars picks (C locale): the same characters as std::to_chars, computed
// exactly in 64/128-bit integers for 2^-32 <= |v| < 2^54 in fixed notation (what mesh
// coordinates usually hold; about twice as fast) and by std::to_chars elsewhere. -0 is
// written as 0. Needs 32 bytes of room (bytes past the number may be overwritten; the
// number is at most 24) and returns the end of the number.
char* format_double(char* out, double v);
inline char* format_uint(char* out, uint64_t v) { return std::to_chars(out, out + 24, v).ptr; }

inline constexpr char kDigitPairs[] =
    "0001020304050607080910111213141516171819202122232425262728293031323334353637383940414243444546474849"
    "5051525354555657585960616263646566676869707172737475767778798081828384858687888990919293949596979899";

// The four ASCII digits of every i < 10^4 (with leading zeros), the first in the
// lowest byte, so that digits are put together in registers and stored as whole
// words: building them in memory a byte pair at a time and reading them back in
// bigger pieces stalls the store-to-load forwarding. (40 KB, read-only.)
inline constexpr std::array<uint32_t, 10000> kFourDigits = [] {
  std::array<uint32_t, 10000> t{};
  for (uint32_t i = 0; i < 10000; ++i)
    t[i] = uint32_t('0' + i / 1000) | uint32_t('0' + i / 100 % 10) << 8 | uint32_t('0' + i / 10 % 10) << 16 |
           uint32_t('0' + i % 10) << 24;
  return t;
}();

// Eight ASCII digits of v < 10^8, the first in the lowest byte.
inline uint64_t ascii8(uint32_t v) { return uint64_t(kFourDigits[v / 10000]) | uint64_t(kFourDigits[v % 10000]) << 32; }

// The decimal digits of v, as format_uint. Needs 16 bytes of room (it writes whole
// words: bytes past the digits may be overwritten) and returns the digits' end.
inline char* format_index(char* out, uint32_t v) {
  static constexpr uint32_t pow10[10] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000};
  // The digit count from the bit length (1233 / 4096 ~ log10 2), corrected by one compare.
  const int approx = ((32 - __builtin_clz(v | 1)) * 1233) >> 12;
  const int len = approx + ((v | 1) >= pow10[approx] ? 1 : 0);
  if (len <= 8) {
    const uint64_t w = ascii8(v) >> (8 * (8 - len));  // the leading zeros dropped
    std::memcpy(out, &w, 8);
  } else {
    const uint32_t high = v / 100000000;  // 1..42
    std::memcpy(out, kDigitPairs + 2 * high + (high < 10 ? 1 : 0), 2);
    const uint64_t w = ascii8(v % 100000000);
    std::memcpy(out + len - 8, &w, 8);
  }
  return out + len;
}

// A growing output buffer written through a raw cursor (no per-item allocation).
class OutBuffer {
 public:
  explicit OutBuffer(size_t reserve = 1 << 16) { buf_.resize(reserve); }
  // Room for n more bytes; returns the cursor.
  char* room(size_t n) {
    if (len_ + n > buf_.size()) buf_.resize(std::max(buf_.size() * 2, len_ + n));
    return buf_.data() + len_;
  }
  void commit(char* cursor) { len_ = size_t(cursor - buf_.data()); }
  void append(std::string_view s) {
    char* c = room(s.size());
    std::memcpy(c, s.data(), s.size());
    len_ += s.size();
  }
  void put_uint(uint64_t v) { commit(format_uint(room(24), v)); }
  void put_double(double v) { commit(format_double(room(32), v)); }
  void put_char(char ch) {
    char* c = room(1);
    *c = ch;
    ++len_;
  }
  std::string take() {
    buf_.resize(len_);
    return std::move(buf_);
  }

 private:
  std::string buf_;
  size_t len_ = 0;
};

}  // namespace topmod::io_detail
