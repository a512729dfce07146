#include "io/text_scan.h"

#include <array>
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

constexpr std::array<uint64_t, 20> kPow10u = [] {
  std::array<uint64_t, 20> t{};
  t[0] = 1;
  for (size_t i = 1; i < t.size(); ++i) t[i] = t[i - 1] * 10;
  return t;
}();

// The decimal digit count of 0 < v < 10^19: from the bit length (1233 / 4096 ~ log10 2),
// corrected by one compare.
inline int digit_count(uint64_t v) {
  const int approx = ((64 - __builtin_clzll(v)) * 1233) >> 12;
  return approx + (v >= kPow10u[size_t(approx)] ? 1 : 0);
}

// Sixteen ASCII digits of v < 10^16, in order, as two little-endian words.
struct Digits16 {
  uint64_t a, b;
};
inline Digits16 ascii16(uint64_t v) { return {ascii8(uint32_t(v / 100000000)), ascii8(uint32_t(v % 100000000))}; }

using u128 = unsigned __int128;

// Per binary exponent e = -32..53 of a double in [2^e, 2^(e+1)): the decimal scale
// s = ceil((52 - e) log10 2), which makes one unit in the last place 1 to 10 units
// wide, and k = 54 - e - s, so that the value times 10^s is (4 m) * 5^s / 2^k for the
// 53-bit mantissa m. s is 0..26, k is 1..60.
struct Scale {
  uint64_t pow5;
  int s, k;
};
constexpr int kMinExponent = -32, kMaxExponent = 53;
constexpr std::array<Scale, kMaxExponent - kMinExponent + 1> kScales = [] {
  std::array<Scale, kMaxExponent - kMinExponent + 1> t{};
  for (int e = kMinExponent; e <= kMaxExponent; ++e) {
    const int n = 52 - e;
    // (n * 78913) >> 18 = floor(n log10 2) for |n| < 1650; n log10 2 is an integer only for n = 0.
    const int s = n == 0 ? 0 : ((n * 78913) >> 18) + 1;
    uint64_t p = 1;
    for (int i = 0; i < s; ++i) p *= 5;
    t[size_t(e - kMinExponent)] = {p, s, 54 - e - s};
  }
  return t;
}();
// What shortest_decimal relies on: k in 1..60, and one unit in the last place, 4 * 5^s
// / 2^k in quarter units, between 1 and 10.
static_assert([] {
  for (const Scale& sc : kScales) {
    const unsigned __int128 unit = (unsigned __int128)(4) * sc.pow5, one = (unsigned __int128)(1) << sc.k;
    if (sc.k < 1 || sc.k > 60 || unit < one || unit >= 10 * one) return false;
  }
  return true;
}());

// The shortest decimal q * 10^exp10 that reads back as the positive finite double
// with these bits, and of those the closest to it (an exact tie to the even q): the
// digits std::to_chars prints. The interval of reals that read back as the double
// (its bounds included when the mantissa is even: IEEE round-half-even on reading) is
// scaled by 10^s to 1 to 10 units wide; then a multiple of ten inside it is the one
// shorter candidate (the idea of Giulietti's Schubfach, 2020), and otherwise the
// shortest are the integers inside, of which the one nearest the value is taken. For
// 2^-32 <= value < 2^54 all this is exact in integers: the scaled value is one 128-bit
// product, and the bounds differ from it by less than 5 * 2^k, so their fractions fit
// 64 bits. False elsewhere, and in the rare case (a power of two, where the interval
// is narrower) that no integer lies inside at this scale.
bool shortest_decimal(uint64_t bits, uint64_t& q, int& exp10) {
  const int e = int((bits >> 52) & 0x7ff) - 1023;
  if (e < kMinExponent || e > kMaxExponent) return false;
  const Scale& sc = kScales[size_t(e - kMinExponent)];
  const int k = sc.k;
  const uint64_t frac = bits & ((uint64_t(1) << 52) - 1);
  const uint64_t m2 = frac | (uint64_t(1) << 52);
  const bool accept_bounds = (m2 & 1) == 0;
  // The value in quarter units in the last place, scaled: floor vr, fraction f / 2^k.
  const u128 pv = u128(4 * m2) * sc.pow5;
  const uint64_t vr = (uint64_t(pv) >> k) | (uint64_t(pv >> 64) << (64 - k));
  const uint64_t below = (uint64_t(1) << k) - 1;
  const uint64_t f = uint64_t(pv) & below;
  // The bounds: half a unit above, half (a quarter below a power of two, where the gap
  // below is half as big) below; as fractions over 2^k beside vr.
  const uint64_t up = f + 2 * sc.pow5;
  const int64_t down = int64_t(f) - int64_t(frac != 0 ? 2 * sc.pow5 : sc.pow5);
  // The integers inside the interval: lo..hi.
  const uint64_t hi = vr + (up >> k) - ((up & below) == 0 && !accept_bounds ? 1 : 0);
  const uint64_t lo = vr + uint64_t(down >> k) + ((uint64_t(down) & below) == 0 && accept_bounds ? 0 : 1);
  const uint64_t hi10 = hi / 10;
  if (hi - hi10 * 10 <= hi - lo) {
    // The one multiple of ten inside (the interval is narrower than 10), without the
    // zeros it ends in: at most 16, removed 8, 4, 2, 1 at a time.
    uint64_t r = hi10;
    int j = 1;
    if (r % 100000000 == 0) r /= 100000000, j += 8;
    if (r % 10000 == 0) r /= 10000, j += 4;
    if (r % 100 == 0) r /= 100, j += 2;
    if (r % 10 == 0) r /= 10, j += 1;
    q = r;
    exp10 = j - sc.s;
    return true;
  }
  if (lo > hi) return false;
  // The integer nearest the value (a tie to even), kept inside.
  const uint64_t half = uint64_t(1) << (k - 1);
  const uint64_t nearest = vr + ((f > half || (f == half && (vr & 1))) ? 1 : 0);
  q = std::min(std::max(nearest, lo), hi);
  exp10 = -sc.s;
  return true;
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
  uint64_t bits;
  std::memcpy(&bits, &v, 8);
  uint64_t q;
  int exp10;
  if (shortest_decimal(bits & ~(uint64_t(1) << 63), q, exp10)) {
    const int len = digit_count(q);  // <= 17
    const int x = len - 1 + exp10;   // the decimal exponent of the first digit, -10..16 here
    // std::to_chars takes the shorter of fixed and scientific notation (fixed on a tie):
    // fixed is x + 1 characters for an integer, len + 1 with a point inside, len + 1 - x
    // for 0.000ddd; scientific len + (len > 1) + 4 ("d.ddde-07").
    const int point = len > 1 ? 1 : 0;
    if (x < 0 ? -x <= 3 + point : (x < len - 1 || x <= len + point + 3)) {
      // Every piece is stored straight into place, left to right, as fixed-size
      // stores whose bytes past the number are overwritten by the next piece or lie
      // beyond the end (within the 32 bytes; fixed notation here is at most 24).
      // The digits, left-aligned to 17: the first, then sixteen as two words.
      const uint64_t digits = q * kPow10u[size_t(17 - len)];
      const uint64_t first = digits / 10000000000000000ull;
      const Digits16 w = ascii16(digits - first * 10000000000000000ull);
      char* p = out;
      if (v < 0) *p++ = '-';
      if (x < 0) {  // 0.000ddd: at most three zeros after the point when fixed is shorter
        std::memcpy(p, "0.000000", 8);
        p += 1 - x;
        *p = char('0' + first);
        std::memcpy(p + 1, &w.a, 8);
        std::memcpy(p + 9, &w.b, 8);
        return p + len;
      }
      if (x >= len - 1) {  // an integer: the digits, then zeros (x <= 16)
        *p = char('0' + first);
        std::memcpy(p + 1, &w.a, 8);
        std::memcpy(p + 9, &w.b, 8);
        return p + x + 1;
      }
      if (x < 8) {  // d.ddd with 1 to 8 digits before the point
        *p = char('0' + first);
        std::memcpy(p + 1, &w.a, 8);  // the integer part's other x digits are its first x bytes
        p[x + 1] = '.';
        // The digits after the point: the two words shifted down by x bytes.
        const int shift = 8 * x;
        const uint64_t fa = (w.a >> shift) | ((w.b << 1) << (63 - shift)), fb = w.b >> shift;
        std::memcpy(p + x + 2, &fa, 8);
        std::memcpy(p + x + 10, &fb, 8);
        return p + len + 1;
      }
    }
  }
  return std::to_chars(out, out + 32, v).ptr;
}

}  // namespace topmod::io_detail
