// Numbers in text: the writer's shortest form is exactly std::to_chars's and parses
// back to the same double; the reader's fast path agrees with std::from_chars.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>

#include "io/text_scan.h"

namespace topmod::io_detail {
namespace {

std::string ours(double v) {
  char buf[40];
  return std::string(buf, format_double(buf, v));
}
std::string theirs(double v) {
  char buf[40];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
double parse(const std::string& s) {
  Scanner sc(s);
  double d = -1;
  EXPECT_TRUE(sc.number(d)) << s;
  EXPECT_TRUE(sc.at_end()) << s;
  return d;
}

TEST(NumberText, FormatIsToCharsAndRoundTrips) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  auto check = [&](double v) {
    if (!std::isfinite(v)) return;
    ++checked;
    const std::string a = ours(v);
    if (v != 0) {
      ASSERT_EQ(a, theirs(v)) << std::hexfloat << v;
    } else {
      ASSERT_EQ(a, "0");  // -0 too
    }
    const double back = parse(a);
    ASSERT_EQ(back, v) << a;
  };
  for (int i = 0; i < 300000; ++i) {
    const double x = u(rng);
    char t[40];
    switch (i % 6) {
      case 0:  // short decimals of every length and scale
        std::snprintf(t, sizeof t, "%.*g", int(rng() % 17) + 1, x * std::pow(10.0, int(rng() % 44) - 22));
        check(std::strtod(t, nullptr));
        break;
      case 1:
        check(x * std::pow(10.0, int(rng() % 80) - 40));
        break;
      case 2: {
        const uint64_t bits = rng();
        double d;
        std::memcpy(&d, &bits, 8);
        check(d);
        break;
      }
      case 3:
        check(double(int64_t(rng() % 20000001) - 10000000) / std::pow(10.0, int(rng() % 12)));
        break;
      case 4:
        check(std::round(x * 1e6) * std::pow(10.0, int(rng() % 36) - 14));
        break;
      default:
        check(double(int64_t(rng() >> (rng() % 64))));
    }
  }
  for (double v : {1e-7,
                   9.999999999999999e-8,
                   1e15,
                   999999999999999.9,
                   1e14,
                   0.1,
                   0.3,
                   0.1 + 0.2,
                   1e-5,
                   1e-4,
                   5e-324,
                   2.2250738585072014e-308,
                   1.7976931348623157e308,
                   100.0,
                   1e21,
                   1e22,
                   1e23,
                   123456789012345.0,
                   0.5,
                   1.0 / 3,
                   2.0 / 3,
                   4503599627370496.0,
                   9007199254740993.0,
                   0.0,
                   -0.0}) {
    check(v);
    check(-v);
  }
  EXPECT_GT(checked, 300000);
}

TEST(NumberText, FastDecimalAgreesWithFromChars) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 300000; ++i) {
    std::string s;
    if (rng() % 3 == 0) s += rng() % 2 ? "-" : "+";
    const int int_digits = int(rng() % 12), frac_digits = int(rng() % 12);
    for (int k = 0; k < int_digits; ++k) s += char('0' + rng() % 10);
    if (frac_digits || rng() % 2) {
      s += '.';
      for (int k = 0; k < frac_digits; ++k) s += char('0' + rng() % 10);
    }
    if (rng() % 3 == 0) (s += 'e') += std::to_string(int(rng() % 60) - 30);
    Scanner sc(s);
    double d = 0;
    const bool ok = sc.number(d);
    const char* b = s.data() + (s[0] == '+' ? 1 : 0);
    double want = 0;
    const auto r = std::from_chars(b, s.data() + s.size(), want);
    ASSERT_EQ(ok, r.ec == std::errc()) << s;
    if (!ok) continue;
    ASSERT_EQ(d, want) << s;
    ASSERT_EQ(sc.p, r.ptr) << s;
  }
  // The fast path stops where from_chars does.
  for (const char* s : {"1.5e", "1.5e+", "2.", ".5", "7e3x", "-0", "00012.50"}) {
    Scanner sc(s);
    double d = 0;
    ASSERT_TRUE(sc.number(d)) << s;
    double want = 0;
    const auto r = std::from_chars(s, s + std::strlen(s), want);
    EXPECT_EQ(d, want) << s;
    EXPECT_EQ(sc.p, r.ptr) << s;
  }
  for (const char* s : {"", ".", "-", "+", "e5", "x1"}) {
    Scanner sc(s);
    double d = 0;
    EXPECT_FALSE(sc.number(d)) << s;
  }
}

}  // namespace
}  // namespace topmod::io_detail
