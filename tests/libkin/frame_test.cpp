#include "kin/frame.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kin/error.hpp"

namespace kin {
namespace {

std::vector<std::string> names(const Frame& f) {
  std::vector<std::string> out;
  for (const auto& c : f.columns()) out.push_back(c.name);
  return out;
}

TEST(Frame, CanonicalColumnsTakeTheirPlaceWhateverTheOrderAdded) {
  Frame f;
  f.resize(3);
  f.add_real("eps_s");
  f.add_real("vy");
  f.add_real("x");
  f.add_integer("id");
  f.add_real("dvx");
  f.add_real("y");
  EXPECT_EQ(names(f), (std::vector<std::string>{"id", "x", "y", "vy", "eps_s", "dvx"}));
}

TEST(Frame, ColumnsFollowResize) {
  Frame f;
  f.add_real("x");
  f.resize(4);
  EXPECT_EQ(f.real("x").size(), 4u);
  f.add_integer("id");
  EXPECT_EQ(f.integer("id").size(), 4u);
}

TEST(Frame, WrongTypeOrMissingColumnThrowsNamingIt) {
  Frame f;
  f.resize(1);
  f.add_integer("id");
  try {
    f.real("id");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'id'"), std::string::npos);
  }
  EXPECT_THROW(f.real("nosuch"), Error);
  EXPECT_THROW(f.add("id", ColumnType::Real), Error);
}

TEST(Frame, ViewsStayValidWhenColumnsAreAddedOrRemoved) {
  Frame f;
  f.resize(3);
  auto vx = f.add_real("vx");
  vx[2] = 7.0;
  // Canonical columns go in front of vx, extras after it: both move the column list.
  for (const char* c : {"x", "y", "dvx", "eps_s", "w", "radius", "omegaz"}) f.add_real(c);
  f.add_integer("id");
  f.remove("y");
  EXPECT_EQ(vx.data(), f.real("vx").data());
  EXPECT_EQ(vx[2], 7.0);
}

TEST(Frame, SelectKeepsNamedColumnsInStableOrder) {
  Frame f;
  f.resize(2);
  f.add_integer("id");
  f.add_real("x");
  f.add_real("vx");
  f.select({"vx", "id"});
  EXPECT_EQ(names(f), (std::vector<std::string>{"id", "vx"}));
  EXPECT_THROW(f.select({"x"}), Error);
}

TEST(Frame, EqualityIsBitwiseOnReals) {
  Frame a;
  a.resize(1);
  a.add_real("x")[0] = std::nan("");
  Frame b = a;
  EXPECT_TRUE(a == b);
  b.real("x")[0] = -0.0;
  a.real("x")[0] = 0.0;
  EXPECT_FALSE(a == b);
}

TEST(Metadata, KeepsInsertionOrderAndParsesNumbers) {
  Metadata m;
  m.set("pressure", 1.5);
  m.set("name", std::string("run one"));
  m.set("pressure", 2.0);
  ASSERT_EQ(m.entries().size(), 2u);
  EXPECT_EQ(m.entries()[0].first, "pressure");
  EXPECT_EQ(*m.number("pressure"), 2.0);
  EXPECT_FALSE(m.number("absent").has_value());
  EXPECT_THROW(m.number("name"), Error);
}

}  // namespace
}  // namespace kin
