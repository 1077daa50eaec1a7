#pragma once
// What every frame kin reads, writes or is given holds (DESIGN.md, "The frame model"), checked in
// one place: by the readers and writers of every format (formats wraps each in it), and for
// frames a library or Python user makes. A frame that breaks one is refused with a sentence
// naming what is wrong, never passed on for an analysis to abort on or a writer to write in a
// form that cannot be read back.
#include <cstdint>
#include <optional>

#include "kin/frame.hpp"

namespace kin {

// Throws kin::Error naming the first invariant the frame breaks:
// - the dimension is 2 or 3;
// - the box's edge lengths are finite and positive, its origin, tilts and (sheared) shear rate
//   finite;
// - the positions (x, y, and z in 3D) are finite, where the frame has them;
// - every column name and metadata key is non-empty and printable (no control characters: a
//   newline or tab in one breaks every text format), and no metadata value holds a control
//   character other than a tab (a line break ends a text format's header line).
// (A Frame cannot hold two columns of one name: the readers refuse a file that names one twice.)
void check_frame(const Frame& frame);
// Its two parts: all but the positions (a table read as frames holds rows, not grains), and the
// positions.
void check_frame_header(const Frame& frame);
void check_positions(const Frame& frame);
// A column's name, as check_frame takes it: for a reader to check the columns it passes over too.
void check_column_name(std::string_view name);

// A frame's dimension against the first of its source (a reader, a writer, a run): a source
// holds one dimension. Throws kin::Error "the frame is 3D, the frames before it are 2D".
class DimensionCheck {
 public:
  void check(const Frame& frame);

 private:
  std::optional<int> dim_;
};

// Puts the positions into the box (DESIGN.md: positions are wrapped into the box), so that
// every analysis may take a grain's position as its place in the primary cell:
// - along a periodic axis a grain outside is moved to its image inside (vx follows across a
//   Lees-Edwards face: the image moves at the shear velocity). Across the y face of a box that is
//   tilted but has no shear rate (a LAMMPS dump of a sheared run before --gdot) the image's
//   velocity is unknown: where the frame has velocities such grains stay where they are until the
//   rate is set, when kin::resolve_shear_rate places them.
// - along a non-periodic axis a grain may lie outside by its radius (a grain pressed into a wall;
//   without a radius, by 5% of the box: a file's box may be its walls') and round-off; further
//   out the frame is refused, naming the grain.
// With `strict` (a box the user gave, which the file's positions must fit), every axis is a
// non-periodic one for the test, and the grains within the tolerance are then wrapped.
// Returns how many grains were moved.
std::size_t place_in_box(Frame& frame, bool strict = false);

}  // namespace kin
