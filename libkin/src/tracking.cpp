#include "kin/tracking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kin/affine.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin {

namespace {

double rate_of(const Box& box) { return box.sheared ? box.shear_rate : 0.0; }

struct Step {
  Vec3 nonaffine;  // rb' - ra - affine
  Vec3 full;       // rb' - ra
  int images_b;    // rb' = rb + images_b b + ... (the times the grain crossed the y face)
};

// The displacement of a grain from ra (in box a) to rb (in box b), dt later, the affine flow's
// rates ga and gb then and now: over the images of rb near the one that minimum_image would pick,
// the one whose nonaffine part is shortest.
Step grain_step(const Vec3& ra, const Box& a, double ga, const Vec3& rb, const Box& b, double gb, double dt, int dim) {
  const double yca = a.centre()[1], ycb = b.centre()[1];
  const double stretch = b.length(1) / a.length(1);
  const double y_expected = ycb + (ra[1] - yca) * stretch;
  const auto x_affine = [&](const Vec3& r) { return 0.5 * dt * (ga * (ra[1] - yca) + gb * (r[1] - ycb)); };
  const auto step = [&](const Vec3& r) {
    return Vec3{r[0] - ra[0] - x_affine(r), r[1] - y_expected, dim == 3 ? r[2] - ra[2] : 0.0};
  };
  // The image counts that bring the step nearest: first guesses from the step itself, then the
  // neighbours of each guess (a tilt, or the trapezoid's dependence on y, can move the best one).
  const Vec3 d0 = step(rb);
  const int nc0 = dim == 3 && b.periodic[2] ? -static_cast<int>(std::nearbyint(d0[2] / b.length(2))) : 0;
  const int nb0 = b.periodic[1] ? -static_cast<int>(std::nearbyint(d0[1] / b.length(1))) : 0;
  Step best{d0, {}, 0};
  double best2 = std::numeric_limits<double>::infinity();
  const auto consider = [&](int nb, int nc) {
    const Vec3 shift = b.image_shift(0, nb, nc);
    const Vec3 r{rb[0] + shift[0], rb[1] + shift[1], rb[2] + shift[2]};
    Vec3 d = step(r);
    const double na = b.periodic[0] ? std::nearbyint(d[0] / b.length(0)) : 0.0;
    d[0] -= na * b.length(0);
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (d2 < best2) {
      best2 = d2;
      best.nonaffine = d;
      best.full = {d[0] + x_affine(r), y_expected - ra[1] + d[1], d[2]};
      best.images_b = nb;
    }
  };
  consider(nb0, nc0);
  // Shorter than half the height (and depth): another image across y (z) is longer along y (z)
  // alone. The common case, and a third of kin-msd's reading time when the nine were tried.
  const int zs = dim == 3 && b.periodic[2] ? 1 : 0, ys = b.periodic[1] ? 1 : 0;
  double reach = std::numeric_limits<double>::infinity();
  if (ys) reach = std::min(reach, 0.5 * b.length(1));
  if (zs) reach = std::min(reach, 0.5 * b.length(2));
  if (best2 < reach * reach) return best;
  for (int nc = nc0 - zs; nc <= nc0 + zs; ++nc) {
    for (int nb = nb0 - ys; nb <= nb0 + ys; ++nb) {
      if (nb != nb0 || nc != nc0) consider(nb, nc);
    }
  }
  return best;
}

}  // namespace

// The image across the y face moves with the boxes' shear velocity (the trapezoid rule again,
// exact for a constant one), and up with the height.
Vec3 GrainTracker::image_travel_to(const Box& box, double t) const {
  const Box& last = boxes_.back();
  return {image_travel_[0] + 0.5 * (t - time_) * (rate_of(last) * last.length(1) + rate_of(box) * box.length(1)),
          box.length(1) - boxes_.front().length(1), 0.0};
}

bool ids_in_file_order(const Frame& frame) {
  const auto* ids = frame.meta.find("ids");
  return ids && *ids == "order";
}

std::optional<std::size_t> GrainTracker::find(std::int64_t id) const {
  const auto it = index_.find(id);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

GrainTracker::GrainTracker() : GrainTracker(Options{}) {}

GrainTracker::GrainTracker(Options options) : options_(options) {}

void GrainTracker::add(const Frame& frame) {
  if (!frame.has("id")) throw Error("the frame has no id column: grains are followed by id");
  // The affine part is kin's shear (flow x, gradient y): a box sheared otherwise is refused.
  frame.box.require_xy_shear();
  const auto id = frame.integer("id");
  const auto x = frame.real("x"), y = frame.real("y");
  const auto z = frame.dim == 3 ? frame.real("z") : std::span<const double>();
  for (std::size_t k = 0; k < id.size(); ++k) {
    // (A NaN would make every later step of the grain NaN, and its image count undefined.)
    if (!std::isfinite(x[k]) || !std::isfinite(y[k]) || (frame.dim == 3 && !std::isfinite(z[k]))) {
      throw Error("grain " + std::to_string(id[k]) + " has a position that is not finite");
    }
  }
  // A time between frames given wins over the frames' own (whose text may be too short for them).
  double t = frame.time;
  if (options_.dt) {
    if (!std::isnan(t)) {
      const std::string note = "the frames' times are not used: they are spaced by the time between frames given";
      if (std::find(notes_.begin(), notes_.end(), note) == notes_.end()) notes_.push_back(note);
    }
    t = static_cast<double>(frames_) * *options_.dt;
  } else if (std::isnan(t)) {
    throw Error("the frame carries no time: give the time between frames (--dt)");
  }
  if (frames_ == 0) {
    dim_ = frame.dim;
    ids_.assign(id.begin(), id.end());
    for (std::size_t i = 0; i < ids_.size(); ++i) {
      if (!index_.emplace(ids_[i], i).second) throw Error("id " + std::to_string(ids_[i]) + " is in the frame twice");
    }
    positions_.resize(ids_.size());
    displacements_.assign(ids_.size(), Vec3{0.0, 0.0, 0.0});
    crossings_.assign(ids_.size(), 0);
    image_travel_ = {0.0, 0.0, 0.0};
    travels_ = {image_travel_};
    ids_in_file_order_ = ids_in_file_order(frame);
    if (ids_in_file_order_) {
      notes_.push_back(
          "the ids are the rows' order in the file (it holds none): grains are followed while their "
          "count stays " +
          std::to_string(ids_.size()));
    }
    last_.resize(ids_.size());
    for (std::size_t i = 0; i < ids_.size(); ++i) {
      last_[i] = positions_[i] = {x[i], y[i], dim_ == 3 ? z[i] : 0.0};
    }
    present_.assign(ids_.size(), true);
    last_frame_.assign(ids_.size(), 0);
    boxes_ = {frame.box};
    flows_ = {affine_shear_rate(frame)};
    times_ = {t};
    time_ = t;
    frames_ = 1;
    return;
  }
  if (frame.dim != dim_) {
    throw Error("the frame is " + std::to_string(frame.dim) + "D, the first was " + std::to_string(dim_) + "D");
  }
  if (ids_in_file_order_ && id.size() != ids_.size()) {
    throw Error("the grain count changes (" + std::to_string(ids_.size()) + " in the first frame, " +
                std::to_string(id.size()) +
                " in this one) and the ids are the rows' order in the file: grains cannot be followed");
  }
  if (!(t > time_)) {
    throw Error("the frame's time " + format_number(t) + " is not after the last frame's (" + format_number(time_) +
                ")");
  }
  const Box& first = boxes_.front();
  for (int a = 0; a < dim_; ++a) {
    if (a != 1 && frame.box.length(a) != first.length(a)) {
      throw Error(std::string("the box's ") + "xyz"[a] + " length changed (" + format_number(first.length(a)) + " -> " +
                  format_number(frame.box.length(a)) + "): only the height may change between frames");
    }
  }
  if (frame.box.length(1) != boxes_.back().length(1)) {
    const std::string note = "the box height changes between frames: its homothety about the centre is removed from y";
    if (std::find(notes_.begin(), notes_.end(), note) == notes_.end()) notes_.push_back(note);
  }
  const double flow = affine_shear_rate(frame);
  std::vector<bool> seen(ids_.size(), false);
  std::int64_t strangers = 0, common = 0;
  Vec3 drift{0.0, 0.0, 0.0};  // the sum of this step's nonaffine displacements
  for (std::size_t k = 0; k < id.size(); ++k) {
    // Most runs keep their rows in one order: the row's own index first, the map when not.
    std::size_t i = k;
    if (k >= ids_.size() || ids_[k] != id[k]) {
      const auto it = index_.find(id[k]);
      if (it == index_.end()) {
        ++strangers;
        continue;
      }
      i = it->second;
    }
    if (seen[i]) throw Error("id " + std::to_string(id[k]) + " is in the frame twice");
    seen[i] = true;
    ++common;
    const Vec3 r{x[k], y[k], dim_ == 3 ? z[k] : 0.0};
    const auto from = static_cast<std::size_t>(last_frame_[i]);
    const Step d = grain_step(last_[i], boxes_[from], flows_[from], r, frame.box, flow, t - times_[from], dim_);
    // The grain followed is the reference's, crossings_ images of the b vector from the rows
    // since: it moved as the row did, plus that many times the image's travel.
    const Vec3 travel = image_travel_to(frame.box, t);
    for (int a = 0; a < 3; ++a) {
      positions_[i][a] += d.nonaffine[a];
      displacements_[i][a] += d.full[a] + static_cast<double>(crossings_[i]) * (travel[a] - travels_[from][a]);
      drift[a] += d.nonaffine[a];
    }
    crossings_[i] += d.images_b;
    last_[i] = r;
    last_frame_[i] = frames_;
  }
  if (common == 0) throw Error("the frame has no id in common with the first frame");
  if (options_.remove_drift) {
    for (double& a : drift) a /= static_cast<double>(common);
    for (std::size_t i = 0; i < ids_.size(); ++i) {
      if (!seen[i]) continue;
      for (int a = 0; a < 3; ++a) positions_[i][a] -= drift[a];
    }
    const std::string note = "each step's mean nonaffine displacement (the flow's drift) is taken off";
    if (std::find(notes_.begin(), notes_.end(), note) == notes_.end()) notes_.push_back(note);
  }
  missing_ = 0;
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    present_[i] = seen[i];
    missing_ += !seen[i];
  }
  strangers_ = strangers;
  image_travel_ = image_travel_to(frame.box, t);
  travels_.push_back(image_travel_);
  boxes_.push_back(frame.box);
  flows_.push_back(flow);
  times_.push_back(t);
  time_ = t;
  ++frames_;
}

}  // namespace kin
