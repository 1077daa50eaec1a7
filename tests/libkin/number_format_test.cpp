#include "kin/number_format.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

namespace kin {
namespace {

TEST(NumberFormat, EveryDoubleRoundTripsBitForBit) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 200000; ++k) {
    const double v = std::bit_cast<double>(rng());
    if (std::isnan(v)) continue;
    const auto back = parse_double(format_number(v));
    ASSERT_TRUE(back.has_value()) << format_number(v);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(*back), std::bit_cast<std::uint64_t>(v)) << format_number(v);
  }
}

// append_number has its own layout of the shortest digits; it must write what std::to_chars
// writes, byte for byte, on every kind of double: random bit patterns (subnormals, huge, tiny),
// short decimals (what dumps hold), integers, powers of ten and the values next to them.
TEST(NumberFormat, WritesWhatToCharsWrites) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto expect_same = [](double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    // But for NaN: to_chars writes "-nan" for a NaN with its sign bit set, kin "nan" for every
    // NaN (a NaN has no sign a reader keeps).
    const std::string want = std::isnan(v) ? "nan" : std::string(buf, r.ptr);
    ASSERT_EQ(format_number(v), want) << std::bit_cast<std::uint64_t>(v);
  };
  for (int k = 0; k < 300000; ++k) {
    expect_same(std::bit_cast<double>(rng()));
    char text[32];
    std::snprintf(text, sizeof text, "%.*g", 1 + static_cast<int>(rng() % 17),
                  normal(rng) * std::pow(10.0, static_cast<double>(rng() % 41) - 20.0));
    expect_same(std::strtod(text, nullptr));
    expect_same(static_cast<double>(static_cast<std::int64_t>(rng() >> (rng() % 64))));
  }
  // Decimals of up to eight digits (a fast path of their own) and the values next to them.
  for (int k = 0; k < 200000; ++k) {
    const double m = static_cast<double>(rng() % 100000000);
    const int x = static_cast<int>(rng() % 32) - 23;
    const double v = x < 0 ? m / std::pow(10.0, -x) : m * std::pow(10.0, x);
    for (double u : {v, std::nextafter(v, 0.0), std::nextafter(v, 1e300)}) expect_same(u);
  }
  for (int x = -325; x <= 310; ++x) {
    const double p = std::pow(10.0, x);
    for (double v : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e300), 2 * p, 5 * p, 9.5 * p}) {
      expect_same(v);
      expect_same(-v);
    }
  }
  for (double v : {std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::denorm_min(),
                   0.0,
                   -0.0,
                   1.0 / 0.0,
                   -1.0 / 0.0,
                   std::numeric_limits<double>::quiet_NaN(),
                   1e15,
                   1e16,
                   123456789012345680.0,
                   0.0001,
                   1.5e-5,
                   99999999.0,
                   99999999.5,
                   100000000.0,
                   1e-15,
                   9.9999999e-16,
                   1.0000001e-15,
                   12345678.0}) {
    expect_same(v);
  }
}

TEST(NumberFormat, IsShortest) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1e-300), "1e-300");
  EXPECT_EQ(format_number(12.0), "12");
  EXPECT_EQ(format_number(-0.0), "-0");
}

TEST(NumberFormat, ParsesWholeTokensOnly) {
  EXPECT_EQ(*parse_double("+2.5"), 2.5);
  EXPECT_EQ(*parse_double("1.6000000000000000e+01"), 16.0);
  EXPECT_FALSE(parse_double("2.5x").has_value());
  EXPECT_FALSE(parse_double("").has_value());
  EXPECT_FALSE(parse_double("1e999").has_value());
  EXPECT_TRUE(std::isnan(*parse_double("nan")));
  EXPECT_EQ(format_number(-std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(*parse_int("-42"), -42);
  EXPECT_FALSE(parse_int("4.0").has_value());
  EXPECT_FALSE(parse_int("99999999999999999999").has_value());
}

// The reference: std::from_chars, the correctly rounded conversion.
std::optional<double> reference(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

TEST(NumberFormat, FastPathAgreesWithFromCharsBitForBit) {
  std::mt19937_64 rng(17);
  auto digits = [&](int n) {
    std::string s;
    for (int k = 0; k < n; ++k) s += static_cast<char>('0' + rng() % 10);
    return s;
  };
  int fast_shaped = 0;
  for (int k = 0; k < 300000; ++k) {
    std::string s;
    if (rng() % 3 == 0) s += rng() % 2 ? "-" : "+";
    // Up to 20 digits a part: the fast path gives up past 19.
    s += digits(static_cast<int>(rng() % (rng() % 4 == 0 ? 21 : 12)));
    if (rng() % 2) {
      s += '.';
      s += digits(static_cast<int>(rng() % (rng() % 4 == 0 ? 21 : 12)));
    }
    if (rng() % 3 == 0) s += std::string(rng() % 2 ? "e" : "E") + (rng() % 2 ? "-" : "") + std::to_string(rng() % 30);
    if (rng() % 50 == 0) s += "x";
    double got = 0.0;
    const bool ok = parse_real(s.data(), s.data() + s.size(), got);
    const auto want = reference(s);
    ASSERT_EQ(ok, want.has_value()) << "'" << s << "'";
    // The same field followed by a blank and more text, as in a row.
    const char* const tails[] = {" 7", "\t12345678901234567", " 1.5 2.5 3.5 4.5"};
    const std::string row = s + tails[rng() % 3];
    double in_row = 0.0;
    const char* end = parse_real_field(row.data(), row.data() + row.size(), in_row);
    ASSERT_EQ(end != nullptr, ok) << "'" << row << "'";
    if (ok) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(*want)) << "'" << s << "'";
      ASSERT_EQ(std::bit_cast<std::uint64_t>(in_row), std::bit_cast<std::uint64_t>(*want)) << "'" << row << "'";
      ASSERT_EQ(end, row.data() + s.size());
      fast_shaped += s.size() < 14;
    }
  }
  EXPECT_GT(fast_shaped, 10000);  // the fast path was exercised, not only the fallback
  // "%g" output, what LAMMPS writes by default.
  for (int k = 0; k < 100000; ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::bit_cast<double>(rng() >> 2) * 1e-300);
    double got = 0.0;
    ASSERT_TRUE(parse_real(buf, buf + std::strlen(buf), got)) << buf;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(*reference(buf))) << buf;
  }
}

// Decimals of 16 to 19 digits next to the midpoint between two doubles: the hardest cases
// for a conversion that rounds twice (to 64 bits, then to 53), and where the shortest text
// of full-precision output lives (17 digits, past the 2^53 of the double fast path).
TEST(NumberFormat, DecimalsNextToMidpointsRoundLikeFromChars) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> decade(-30.0, 30.0);
  int checked = 0;
  for (int k = 0; k < 200000; ++k) {
    const double d = std::pow(10.0, decade(rng)) * (1.0 + static_cast<double>(rng() % 1000) / 1000.0);
    const long double midpoint =
        (static_cast<long double>(d) + static_cast<long double>(std::nextafter(d, HUGE_VAL))) / 2;  // exact
    char buf[64];
    const int precision = 15 + static_cast<int>(rng() % 4);  // 16..19 significant digits
    std::snprintf(buf, sizeof buf, "%.*Le", precision, midpoint);
    std::string s = buf;
    // Also the neighbours in the last digit, on either side of the midpoint.
    const std::size_t e = s.find('e');
    for (int step : {0, -1, 1}) {
      std::string t = s;
      char& last = t[e - 1];
      if ((step < 0 && last == '0') || (step > 0 && last == '9')) continue;
      last = static_cast<char>(last + step);
      double got = 0.0;
      ASSERT_TRUE(parse_real(t.data(), t.data() + t.size(), got)) << t;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(*reference(t))) << t;
      ++checked;
    }
  }
  // Midpoints that are integers, written in full (ties go to the even double).
  for (const char* t :
       {"9007199254740993", "9007199254740995", "18014398509481986", "4611686018427388416", "90071992547409930e-1",
        "0.9007199254740993e16", "9223372036854775807", "9999999999999999999"}) {
    double got = 0.0;
    ASSERT_TRUE(parse_real(t, t + std::strlen(t), got)) << t;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(*reference(t))) << t;
  }
  EXPECT_GT(checked, 500000);
}

// Leading zeros are not significant digits: "0.000" and 17 digits is still a short decimal,
// and a mantissa of 19 digits after them is read exactly.
TEST(NumberFormat, LeadingZerosDoNotCountAsDigits) {
  for (const char* t : {"0.0007913390028361302", "-0.0001234567890123456789", "000000000000000000001.5",
                        "0.00000000000000000000000000001", "-0.0", "00000000000000000000000"}) {
    double got = 0.0;
    ASSERT_TRUE(parse_real(t, t + std::strlen(t), got)) << t;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(*reference(t))) << t;
  }
}

}  // namespace
}  // namespace kin
