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

// Past a few dozen names, columns and keys are found through an index (kin/name_index.hpp):
// every change to the list keeps it right, and a copy has its own.
TEST(Frame, ColumnsAreFoundByNameAmongThousandsAfterEveryKindOfChange) {
  Frame f;
  f.resize(2);
  for (int k = 0; k < 1000; ++k) f.add_real("c" + std::to_string(k))[0] = k;
  f.add_integer("id");  // canonical: before the others, every position after it moves
  f.add_real("x");
  ASSERT_EQ(f.columns().size(), 1002u);
  EXPECT_EQ(f.columns()[0].name, "id");
  EXPECT_EQ(f.columns()[1].name, "x");
  for (int k = 0; k < 1000; k += 37) EXPECT_EQ(f.real("c" + std::to_string(k))[0], k);
  EXPECT_FALSE(f.has("c1000"));
  EXPECT_EQ(f.add_real("c500")[0], 500.0);  // the existing one, not a second
  EXPECT_EQ(f.columns().size(), 1002u);
  f.remove("c3");
  EXPECT_FALSE(f.has("c3"));
  EXPECT_EQ(f.real("c999")[0], 999.0);
  const Frame copy = f;
  f.clear();
  EXPECT_FALSE(f.has("c999"));
  EXPECT_EQ(copy.real("c999")[0], 999.0);
  std::vector<std::string> kept;
  for (int k = 100; k < 200; ++k) kept.push_back("c" + std::to_string(k));
  Frame g = copy;
  g.select(kept);
  EXPECT_EQ(g.columns().size(), 100u);
  EXPECT_EQ(g.real("c150")[0], 150.0);
  EXPECT_FALSE(g.has("c99"));
}

TEST(Metadata, KeysAreFoundAmongThousandsAndStayUnique) {
  Metadata m;
  for (int k = 0; k < 1000; ++k) m.set("k" + std::to_string(k), std::to_string(k));
  m.set("k7", std::string("seven"));
  EXPECT_EQ(m.entries().size(), 1000u);
  EXPECT_EQ(*m.find("k7"), "seven");
  m.erase("k8");
  EXPECT_FALSE(m.has("k8"));
  EXPECT_EQ(*m.find("k999"), "999");
  Metadata other = m;
  EXPECT_TRUE(other == m);
  other.set("k9", std::string("nine"));
  EXPECT_FALSE(other == m);
}

}  // namespace
}  // namespace kin
