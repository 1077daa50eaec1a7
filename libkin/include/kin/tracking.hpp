#pragma once
// Grains followed through time under periodic and Lees-Edwards images: each grain's nonaffine
// position, its reference position plus every step's nonaffine displacement, so that the
// displacement between any two frames (a mean-square displacement's lag, a D2min's reference) is
// the difference of two positions, however often the grain crossed a face.
//
// Frames are matched by id, never by row order. Between two frames a and b (dt apart) a grain's
// displacement is rb' - ra - (affine motion), rb' the image of its position in b that makes it
// shortest (frames sparse enough to move a grain further than Lx/2 affinely are unwrapped
// right; a box flip of LAMMPS's fix deform changes no image). The affine motion:
//   x: the integral of gdot (y - y_c) dt from a to b by the trapezoid rule, gdot the frames'
//      affine flow's rate (kin::affine_shear_rate: the boxes' Lees-Edwards rate unless an
//      analysis chose another flow; 0 for a box that is not sheared), y_c their centres, y the grain's
//      at a and at b (exact for a constant gdot and a grain that moves uniformly in y: the error
//      of a general path is gdot dt (the deviation of its y from the chord), tests/libkin);
//   y: where the box height changes (a constant-pressure run rescales y about the centre), the
//      homothety y_c(b) + (y - y_c(a)) Ly(b) / Ly(a), said in notes().
// The box's other edges must not change length.
//
// Ids the reader made from the rows' order (a VTK or MercuryDPM file holds none; the frame's
// metadata says ids=order) follow the grains only while none is inserted or removed: a frame
// whose grain count differs from the first's is then refused.
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "kin/frame.hpp"

namespace kin {

// Whether the frame's ids are its rows' order in the file (metadata ids=order, set by the
// readers of formats that hold no ids).
bool ids_in_file_order(const Frame& frame);

class GrainTracker {
 public:
  struct Options {
    std::optional<double> dt;  // the time between frames: for frames that carry none, and over theirs
    // Take each step's mean nonaffine displacement (over the grains in both frames) off every
    // grain's: a uniform drift of the whole flow is not the grains' own motion. LAMMPS's shear
    // profile is zero at the box's lower edge, so its grains stream at gdot Ly / 2 along x
    // (kin-shear's flow is centred: no drift to speak of). Said in notes().
    bool remove_drift = false;
  };
  GrainTracker();
  explicit GrainTracker(Options options);

  // The next frame in time: the first is the reference, whose ids are the grains followed.
  // Throws kin::Error for a frame without ids, with ids twice, with no id in common with the
  // reference, not later in time than the last, of another dimension, with a position that is
  // not finite, sheared other than in xy (Box::require_xy_shear), or whose box changed an edge's
  // length other than the height, or whose grain count changed when the ids are file order. A
  // tilted box without a shear rate is a static cell: set the rate on the box first
  // (kin::resolve_shear_rate) when it is a sheared run's.
  void add(const Frame& frame);
  std::int64_t frames() const { return frames_; }

  // The grains followed (the reference frame's ids, in its order), and each one's nonaffine
  // position as of the last frame that held it (present() says whether the last frame did; a
  // grain back after missing frames takes one step from where it was last seen).
  const std::vector<std::int64_t>& ids() const { return ids_; }
  const std::vector<Vec3>& positions() const { return positions_; }
  // Each grain's whole displacement since the reference frame, affine motion included, as of the
  // last frame that held it: its reference position plus this is where it is, unwrapped.
  const std::vector<Vec3>& displacements() const { return displacements_; }
  // How far the image of the cell across the y face has moved relative to the cell since the
  // reference frame: x the integral of the shear velocity gdot Ly dt (trapezoid rule, exact for
  // a constant one; box flips change nothing), y the height's change. A neighbour seen through
  // that image nb times moves nb times this with respect to its own displacement.
  const Vec3& image_travel() const { return image_travel_; }
  // Per grain, how many b vectors (net) its row in the last frame that held it lies from the
  // grain followed since the reference (the times it crossed the y face): that grain is at the
  // row plus crossings times the b vector unwrapped (the box's, image_travel() added to its tilt),
  // plus whole a vectors.
  const std::vector<std::int64_t>& crossings() const { return crossings_; }
  // A grain's index in ids() (and the other per-grain vectors), if it is followed.
  std::optional<std::size_t> find(std::int64_t id) const;
  // Per grain, whether the last frame holds it.
  const std::vector<bool>& present() const { return present_; }
  // Of the last frame: grains of the reference it does not hold; grains it holds that the
  // reference does not (not followed).
  std::int64_t missing() const { return missing_; }
  std::int64_t strangers() const { return strangers_; }
  // The time of the last frame (from the frames, else frames x dt).
  double time() const { return time_; }
  // What a reader should know of how the steps were taken (the height's homothety), once each.
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  Options options_;
  std::int64_t frames_ = 0;
  std::vector<std::int64_t> ids_;
  std::unordered_map<std::int64_t, std::size_t> index_;
  Vec3 image_travel_to(const Box& box, double t) const;  // image_travel() at a next frame
  std::vector<Vec3> positions_, displacements_;
  std::vector<std::int64_t> crossings_;
  Vec3 image_travel_{0.0, 0.0, 0.0};
  std::vector<Vec3> travels_;  // image_travel() at each frame so far
  bool ids_in_file_order_ = false;
  std::vector<bool> present_;
  // Each grain's last position as its frame held it, that frame's box and time.
  std::vector<Vec3> last_;
  std::vector<std::int64_t> last_frame_;
  std::vector<Box> boxes_;     // of each frame so far, for a grain last seen frames ago
  std::vector<double> flows_;  // the affine flow's shear rate of each frame so far
  std::vector<double> times_;
  int dim_ = 0;
  double time_ = 0.0;
  std::int64_t missing_ = 0, strangers_ = 0;
  std::vector<std::string> notes_;
};

}  // namespace kin
