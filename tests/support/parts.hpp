#pragma once
// What a merge's part record must say of the whole run's (kin/part.hpp): the same number of frames,
// and the same frames, so that the whole run merged into it is refused as frames met twice. (The
// records are not equal text: parts keep a run each, the whole run one.)
#include <gtest/gtest.h>

#include <optional>

#include "kin/error.hpp"
#include "kin/part.hpp"

namespace kin::test {

inline void expect_same_frames(const std::optional<PartRecord>& merged, const std::optional<PartRecord>& whole) {
  ASSERT_TRUE(merged.has_value() && whole.has_value());
  EXPECT_EQ(merged->frames(), whole->frames());
  PartRecord again = *merged;
  EXPECT_THROW(again.merge(*whole), Error);
}

}  // namespace kin::test
