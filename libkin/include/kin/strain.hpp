#pragma once
// Local deformation over time, per grain (Falk & Langer, PRE 57, 7192, 1998): the deformation
// gradient F that maps the vectors d0 from a grain to its neighbours in a reference frame best
// onto their vectors d now,
//   F = W V^-1,   W = sum d d0^T,   V = sum d0 d0^T,
// the residual D2min = sum |d - F d0|^2 (the part of the neighbours' motion F cannot carry), and
// strain measures of F.
//
// d follows each neighbour through time (kin::GrainTracker): d = d0 + u_j - u_i + nb t, u the
// grains' whole displacements between the two frames and t how far the image across the y face
// moved (nb the times the neighbour is seen through it). So a neighbour across a periodic or
// Lees-Edwards face is the same image at both times, however far the grains went and whatever
// box flips came between (OVITO and LAMMPS take the minimum image of each displacement instead,
// wrong once a grain moves half a box).
//
// Two conventions, the two programs users compare with:
//   ovito  (OVITO's Atomic Strain modifier): neighbours within the cutoff in the reference
//          frame; D2min = sum |d - F d0|^2, not divided by their count; the Green-Lagrange
//          strain E = (F^T F - I) / 2; von Mises shear strain
//            sqrt(Exy^2 + Exz^2 + Eyz^2 + ((Exx-Eyy)^2 + (Exx-Ezz)^2 + (Eyy-Ezz)^2) / 6),
//          2D (plane strain, Fzz = 1) sqrt(Exy^2 + (Exx-Eyy)^2 / 2); volumetric strain
//          trace(E) / dim.
//   lammps (fix nonaffine/displacement, style d2min, LAMMPS 7Feb2024 on): neighbours within
//          the cutoff in the current frame; D2min divided by their count; E = F^T F - I;
//          volumetric strain trace(E) / dim; shear (deviatoric) strain sqrt(E':E' / 2),
//          E' = E - trace(E)/dim I. Its documentation writes D2min without the division and E
//          as F F^T - I; the fix's source divides, and uses F^T F (whose trace and deviatoric
//          norm are F F^T's: the two measures do not depend on which). Its first output column
//          is sqrt(D2min); kin writes D2min.
// Where a grain has no value (OVITO and LAMMPS write 0) kin writes NaN, counted: a grain not in
// the reference frame, with fewer neighbours than min_neighbours, or with V near singular
// (smallest eigenvalue below min_eigen_ratio times its largest: collinear neighbours).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kin/frame.hpp"
#include "kin/tracking.hpp"

namespace kin {

enum class StrainConvention { Ovito, Lammps };
std::optional<StrainConvention> parse_strain_convention(std::string_view name);  // "ovito", "lammps"
std::string_view to_string(StrainConvention convention);

struct StrainOptions {
  StrainConvention convention = StrainConvention::Ovito;
  // The neighbour distance; 0: 2 d, of `diameter` when given (> 0), else the reference frame's
  // mean (so that a shard, whose first frame is not the run's, measures as the run does).
  double cutoff = 0.0;
  double diameter = 0.0;
  int min_neighbours = 0;  // 0: the dimension (OVITO's rule: 2 in 2D, 3 in 3D)
  double min_eigen_ratio = 1e-3;
};

struct StrainCounts {
  std::size_t grains = 0;
  std::size_t without_reference = 0;                 // NaN: not in the reference frame
  std::size_t too_few_neighbours = 0;                // NaN
  std::size_t near_singular = 0;                     // NaN
  std::size_t lost_pairs = 0;                        // neighbour pairs left out: one grain is not in the other frame
  double cutoff = 0.0;                               // the cutoff used
  StrainCounts& operator+=(const StrainCounts& o) {  // (the counts; the cutoff is the last one's)
    grains += o.grains, without_reference += o.without_reference, too_few_neighbours += o.too_few_neighbours;
    near_singular += o.near_singular, lost_pairs += o.lost_pairs, cutoff = o.cutoff;
    return *this;
  }
};

// Which frame each frame is measured against: `lag` frames before it, or the fixed frame of
// index `frame` (0 the first given). Frames before their reference get nothing.
struct StrainReference {
  std::int64_t lag = 1;
  std::optional<std::int64_t> frame;
};

// Frames in time order in, strain columns added to each one that has its reference:
// D2min, shear_strain, volumetric_strain, F (Fxx Fxy Fyx Fyy; 3D all nine), E (Exx Eyy Exy;
// 3D Exx Eyy Ezz Exy Exz Eyz) and strain_neighbours.
//
// A frame's strain depends on its reference and the frames between them alone: the grains are
// followed from each reference frame anew (a GrainTracker per frame that may be a reference, lag
// of them alive with a lag, one with a fixed frame), so that a part of a run (--shard) given the
// frames its frames are measured against gives each frame the numbers of the whole run, bit for
// bit. The cost of following grains grows with the lag.
class AtomicStrain {
 public:
  // Throws kin::Error on a meaningless option (a negative lag or frame, a lag of 0 without a
  // fixed frame, min_neighbours < 0, a ratio outside [0, 1)).
  AtomicStrain(StrainOptions options, StrainReference reference, GrainTracker::Options tracking = {});
  ~AtomicStrain();
  AtomicStrain(AtomicStrain&&) noexcept;
  AtomicStrain& operator=(AtomicStrain&&) noexcept;

  // The next frame: followed (GrainTracker::add's errors), and given the columns when its
  // reference has come; nullopt for a frame before it. The reference frame itself, with a
  // fixed one, gets F = I. Throws when no cutoff is given and the reference frame has no mean
  // diameter, or when the cutoff is too long for the box (kin::find_pairs).
  std::optional<StrainCounts> add(Frame& frame);
  // The same for frame `index` of the run (from 0; the run's frames need not all come, but a
  // measured frame's reference and the frames between them must), measured or only followed
  // (measure false: a frame another is measured against, not one of the part's own). Throws
  // when a measured frame's reference, or a frame after it, did not come.
  std::optional<StrainCounts> add(Frame& frame, std::int64_t index, bool measure);
  // How the grains were followed (GrainTracker::notes), each once.
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  struct Workspace;  // the trackers from each reference frame alive, and the buffers
  StrainOptions options_;
  StrainReference reference_;
  GrainTracker::Options tracking_;
  std::unique_ptr<Workspace> work_;
  std::int64_t next_index_ = 0;
  std::vector<std::string> notes_;
};

}  // namespace kin
