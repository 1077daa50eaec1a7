#pragma once
// Boxes a user gives for frames whose files hold none, or hold it wrong (DESIGN.md: every frame
// reader takes --box, --box-from, --periodic): YADE's VTK files have no cell, LIGGGHTS's box
// files no periodicity, a text dump of the same run has both.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kin/frame.hpp"

namespace kin::formats {

// "XLO:XHI,YLO:YHI[,ZLO:ZHI][,xy=T][,xz=T][,yz=T]" or edge lengths "LX,LY[,LZ]" (lo at 0); every
// axis periodic (--periodic changes that). Throws kin::UsageError on anything else.
Box parse_box(const std::string& text);

// "x,y", "x,y,z" or "none": the axes that are periodic. Throws kin::UsageError.
std::array<bool, 3> parse_periodic_axes(const std::string& text);

// The start of the readers' note for a file without a box (VTK, H5MD without edges), which a
// box given by the user makes untrue.
inline constexpr std::string_view kBoxAroundPointsNote = "a non-periodic box around the points";
// The same for a box of extents only (LIGGGHTS's VTK box files), untrue once the user says
// which axes are periodic.
inline constexpr std::string_view kBoxExtentsOnlyNote = "no axis is taken as periodic";

class BoxOverride {
 public:
  void set_box(Box box) { box_ = box; }
  void set_periodic(std::array<bool, 3> periodic) { periodic_ = periodic; }
  // The boxes of every frame of `paths` (a kin-readable file or series), matched by step.
  void read_boxes_from(const std::vector<std::string>& paths);
  bool active() const { return box_ || periodic_ || !by_step_.empty(); }
  // Whether frames get a box of the user's (not only periodic axes).
  bool gives_box() const { return box_ || !by_step_.empty(); }
  // Whether frames get the one box the user wrote out (--box), which their positions must fit
  // (not the boxes of another file of the run, --box-from, whose grains wrap as their own do).
  bool gives_own_box() const { return box_ && by_step_.empty(); }
  // Whether frames get periodic axes of the user's (--periodic, or with the box given).
  bool gives_periodicity() const { return periodic_ || gives_box(); }

  // Gives the frame its box: --box-from's for its step (an error when it has none), else
  // --box's, then --periodic's axes. A shear rate the frame carries is kept. Returns what was
  // done, for a note ("" when nothing).
  std::string apply(Frame& frame) const;

 private:
  std::optional<Box> box_;
  std::optional<std::array<bool, 3>> periodic_;
  std::map<std::int64_t, Box> by_step_;
  std::string from_;  // what --box-from named, for messages
};

}  // namespace kin::formats
