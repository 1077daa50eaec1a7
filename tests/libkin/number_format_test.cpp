#include "kin/number_format.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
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
  EXPECT_EQ(*parse_int("-42"), -42);
  EXPECT_FALSE(parse_int("4.0").has_value());
  EXPECT_FALSE(parse_int("99999999999999999999").has_value());
}

}  // namespace
}  // namespace kin
