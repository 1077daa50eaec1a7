#pragma once
// The paper's plane-shear flow (its section II): 2D polydisperse disks under Lees-Edwards shear
// at a prescribed inertial number and constant pressure, prepared from a loose random packing,
// presheared, then recorded at regular strains. Units: the mean diameter d, the areal density
// rho and the pressure P are 1, so the inertial time t_i = d sqrt(rho/P) is 1 and gdot = I.
#include <algorithm>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>

#include "kin/frame.hpp"
#include "kin/sim/simulation.hpp"

namespace kin::sim {

struct PlaneShearParameters {
  double inertial = 0.01;  // I = gdot t_i
  std::int64_t grains = 10000;
  double length = 100.0;        // box length Lx in d
  double polydispersity = 0.2;  // diameters uniform in d (1 +- this)
  double preshear = 5.0;        // strain before recording
  double strain = 15.0;         // strain recorded
  double every = 0.05;          // strain between frames
  std::uint64_t seed = 1;
  ContactLaw law;                       // stiffness in units of P (k_n = 1000 P by default)
  double initial_solid_fraction = 0.4;  // of the loose random packing
  double time_step_fraction = 1.0 / 50.0;

  // Throws kin::Error naming the first parameter out of range.
  void check() const;
};

// Grains placed one by one at random where they overlap no other (random sequential
// addition) in an orthogonal box of length Lx at the given solid fraction: a loose packing
// with no contacts. Velocities follow the affine shear vx = gdot (y - y_centre).
Simulation loose_packing(const PlaneShearParameters& parameters);

class PlaneShearRun {
 public:
  explicit PlaneShearRun(const PlaneShearParameters& parameters);

  // Runs one interval of `every` strain (preshear intervals first). Returns true when the
  // interval ended on a frame to record (fill() then gives it).
  bool advance();
  bool done() const { return intervals_done_ >= preshear_intervals_ + frames_total_; }
  bool presheared() const { return intervals_done_ >= preshear_intervals_; }
  // The current state as a frame: id type radius x y vx vy omegaz, the Box with the
  // Lees-Edwards tilt and shear rate, and metadata (see the .cpp).
  void fill(Frame& frame) const;
  std::int64_t frames_done() const { return std::max<std::int64_t>(0, intervals_done_ - preshear_intervals_); }
  std::int64_t frames_total() const { return frames_total_; }
  std::int64_t intervals_done() const { return intervals_done_; }
  std::int64_t intervals_total() const { return preshear_intervals_ + frames_total_; }
  std::int64_t steps_per_interval() const { return steps_per_interval_; }
  const Simulation& simulation() const { return sim_; }
  const PlaneShearParameters& parameters() const { return parameters_; }

  // Checkpoints: the parameters, the frame counter and the exact simulation state, in a
  // versioned layout that is the same on every machine (little-endian, field by field), under
  // a checksum. `extra` is the caller's, kept inside the checksum and given back by load (kin-
  // shear keeps its frames file's length and checksum there). load throws kin::Error on a
  // checkpoint of another version, a cut one, or one with any byte changed.
  void save(std::ostream& out, std::string_view extra = {}) const;
  static PlaneShearRun load(std::istream& in, std::string* extra = nullptr);

 private:
  PlaneShearRun(const PlaneShearParameters& parameters, Simulation sim);
  void schedule();

  PlaneShearParameters parameters_;
  Simulation sim_;
  std::int64_t steps_per_interval_ = 0, preshear_intervals_ = 0, frames_total_ = 0, intervals_done_ = 0;
};

// A trajectory written beside a checkpoint (kin-shear's frames file): its length and CRC-32 when
// the checkpoint was saved, kept as the checkpoint's extra bytes ("frames BYTES crc CRC"), so that
// a restart can tell the frames file is the one the checkpoint was written beside.
struct FramesRecord {
  std::uint64_t bytes = 0;
  std::uint64_t crc = 0;
  std::string text() const;
  // Throws kin::Error "not a checkpoint of kin-shear (no record of its frames file)" on
  // anything but the text of a record.
  static FramesRecord parse(std::string_view text);
};

}  // namespace kin::sim
