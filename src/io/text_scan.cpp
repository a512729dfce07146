#include "io/text_scan.h"

#include <climits>

namespace topmod::io_detail {

std::string located(const std::string& name, uint64_t line, const std::string& what) {
  return line ? name + ":" + std::to_string(line) + ": " + what : name + ": " + what;
}

void fail(const std::string& name, uint64_t line, const std::string& what) { throw IoError(located(name, line, what)); }

std::string quote(std::string_view token) {
  static const char* hex = "0123456789abcdef";
  std::string out = "'";
  size_t n = 0;
  for (unsigned char c : token) {
    if (++n > 40) {
      out += "...";
      break;
    }
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out + "'";
}

std::string_view checked_text(std::string_view text, const std::string& name, const char* format) {
  auto starts = [&](std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; };
  using namespace std::string_view_literals;
  if (starts("\x00\x00\xfe\xff"sv) || starts("\xff\xfe\x00\x00"sv))
    fail(name, 0, std::string("the file is UTF-32 text; save it as UTF-8 or ASCII to read it as ") + format);
  if (starts("\xfe\xff"sv) || starts("\xff\xfe"sv))
    fail(name, 0, std::string("the file is UTF-16 text; save it as UTF-8 or ASCII to read it as ") + format);
  if (starts("\xef\xbb\xbf"sv)) text.remove_prefix(3);
  if (const void* nul = std::memchr(text.data(), 0, text.size())) {
    // Name the line so that a user can look at it.
    const char* at = static_cast<const char*>(nul);
    uint64_t line = 1;
    for (const char* q = text.data(); q < at; ++q) line += *q == '\n';
    // UTF-16 without a byte order mark puts a NUL next to every ASCII character.
    const bool utf16 = text.size() >= 4 && ((text[0] == 0) != (text[1] == 0)) && ((text[2] == 0) != (text[3] == 0));
    fail(name, line,
         utf16 ? std::string("the file looks like UTF-16 text; save it as UTF-8 or ASCII to read it as ") + format
               : std::string("the file holds binary data (a NUL byte), not ") + format + " text");
  }
  return text;
}

namespace {


constexpr char kPairs[] =
    "0001020304050607080910111213141516171819202122232425262728293031323334353637383940414243444546474849"
    "5051525354555657585960616263646566676869707172737475767778798081828384858687888990919293949596979899";

// Exactly `n` (even) digits of v, most significant first.
inline void put_pairs(char* out, uint32_t v, int n) {
  for (int i = n - 2; i >= 0; i -= 2) {
    std::memcpy(out + i, kPairs + 2 * (v % 100), 2);
    v /= 100;
  }
}

}  // namespace

bool Scanner::slow_number(double& out) {
  const char* b = p;
  if (b < end && *b == '+') ++b;
  auto r = std::from_chars(b, end, out, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range) {
    // from_chars leaves `out` unset: a value too small to represent is zero, one
    // too large is infinite (which readers refuse as a non-finite coordinate).
    const bool negative = *b == '-';
    bool tiny = false;
    for (const char* q = b; q < r.ptr; ++q)
      if ((*q == 'e' || *q == 'E') && q + 1 < r.ptr) tiny = q[1] == '-';
    out = tiny ? (negative ? -0.0 : 0.0) : (negative ? -HUGE_VAL : HUGE_VAL);
  } else if (r.ec != std::errc()) {
    return false;
  }
  p = r.ptr;
  return true;
}

char* format_double(char* out, double v) {
  if (v == 0) {
    *out = '0';
    return out + 1;
  }
  const double a = std::fabs(v);
  // Fast path: a value whose shortest round-trip form has at most 15 significant
  // digits. Every decimal of at most 15 digits maps to a distinct double, so a
  // 15-digit decimal m * 10^-s that parses back to v, stripped of trailing zeros, is
  // the shortest form -- the digits std::to_chars would print.
  if (a >= 1e-7 && a < 1e15) {
    // The decimal exponent of the first digit, from the binary one (maybe one too low):
    // floor(e2 * log10(2)) as 78913 / 2^18.
    uint64_t bits;
    std::memcpy(&bits, &a, 8);
    const int e2 = int((bits >> 52) & 0x7ff) - 1023;
    int x = (e2 * 78913) >> 18;
    for (int attempt = 0; attempt < 3; ++attempt) {
      const int s = 14 - x;
      if (s > 22 || s < -22) break;
      const double scaled = s >= 0 ? a * kPow10[s] : a / kPow10[-s];
      const uint64_t m = uint64_t(scaled + 0.5);
      if (m >= uint64_t(1e15)) {
        ++x;
        continue;
      }
      if (m < uint64_t(1e14)) {
        --x;
        continue;
      }
      const double back = s >= 0 ? double(m) / kPow10[s] : double(m) * kPow10[-s];
      if (back != a) break;
      char digits[16];
      const uint32_t hi = uint32_t(m / 100000000), lo = uint32_t(m % 100000000);
      digits[0] = char('0' + hi / 1000000);
      put_pairs(digits + 1, hi % 1000000, 6);
      put_pairs(digits + 7, lo, 8);
      int len = 15;
      while (digits[len - 1] == '0') --len;
      // std::to_chars takes the shorter of fixed and scientific notation (fixed on a tie).
      const int fixed_len = x >= len - 1 ? x + 1 : (x >= 0 ? len + 1 : len + 1 - x);
      const int sci_len = len + (len > 1 ? 1 : 0) + 2 + (x >= 100 || x <= -100 ? 3 : 2);
      if (fixed_len > sci_len) break;
      if (v < 0) *out++ = '-';
      if (x >= len - 1) {
        std::memcpy(out, digits, size_t(len));
        out += len;
        for (int z = 0; z < x - len + 1; ++z) *out++ = '0';
      } else if (x >= 0) {
        std::memcpy(out, digits, size_t(x + 1));
        out += x + 1;
        *out++ = '.';
        std::memcpy(out, digits + x + 1, size_t(len - x - 1));
        out += len - x - 1;
      } else {
        *out++ = '0';
        *out++ = '.';
        for (int z = 0; z < -x - 1; ++z) *out++ = '0';
        std::memcpy(out, digits, size_t(len));
        out += len;
      }
      return out;
    }
  }
  return std::to_chars(out, out + 32, v).ptr;
}

}  // namespace topmod::io_detail
