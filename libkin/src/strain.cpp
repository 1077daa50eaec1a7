#include "kin/strain.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include "kin/error.hpp"
#include "kin/grains.hpp"
#include "kin/neighbours.hpp"

namespace kin {

std::optional<StrainConvention> parse_strain_convention(std::string_view name) {
  if (name == "ovito") return StrainConvention::Ovito;
  if (name == "lammps") return StrainConvention::Lammps;
  return std::nullopt;
}

std::string_view to_string(StrainConvention convention) {
  return convention == StrainConvention::Ovito ? "ovito" : "lammps";
}

namespace {

constexpr const char* kAxes = "xyz";
constexpr std::int64_t kNotFollowed = -1;

// What a frame must keep to be measured against later.
struct Snapshot {
  std::int64_t index = 0;  // among the frames given, from 0
  Box box;
  std::vector<double> x, y, z;
  std::vector<std::int64_t> grain;      // per row: its index in the tracker, kNotFollowed
  std::vector<Vec3> travel;             // per row: the grain's whole displacement then
  std::vector<std::int64_t> crossings;  // per row: the grain's GrainTracker::crossings() then
  Vec3 image_travel{0.0, 0.0, 0.0};
  std::optional<double> diameter;
};

Snapshot snapshot_of(const Frame& frame, std::int64_t index, const GrainTracker& tracker) {
  Snapshot s;
  s.index = index;
  s.box = frame.box;
  const auto x = frame.real("x"), y = frame.real("y");
  s.x.assign(x.begin(), x.end());
  s.y.assign(y.begin(), y.end());
  if (frame.dim == 3) {
    const auto z = frame.real("z");
    s.z.assign(z.begin(), z.end());
  }
  const auto id = frame.integer("id");
  s.grain.resize(id.size());
  s.travel.resize(id.size());
  s.crossings.resize(id.size());
  for (std::size_t k = 0; k < id.size(); ++k) {
    const auto g = tracker.find(id[k]);
    s.grain[k] = g ? static_cast<std::int64_t>(*g) : kNotFollowed;
    s.travel[k] = g ? tracker.displacements()[*g] : Vec3{0.0, 0.0, 0.0};
    s.crossings[k] = g ? tracker.crossings()[*g] : 0;
  }
  s.image_travel = tracker.image_travel();
  s.diameter = mean_diameter(frame);
  return s;
}

// One neighbour pair in the frame the pairs were found in (rows i < j there), with its vector in
// the reference frame and now.
struct PairVectors {
  std::uint32_t i, j;
  Vec3 d0, d;
};

template <int D>
using Matrix = Eigen::Matrix<double, D, D>;

template <int D>
std::pair<double, double> eigen_range(const Matrix<D>& m) {
  Eigen::SelfAdjointEigenSolver<Matrix<D>> eig;
  eig.computeDirect(m, Eigen::EigenvaluesOnly);
  return {eig.eigenvalues()[0], eig.eigenvalues()[D - 1]};
}

// The strain measures of F in a convention: E, the volumetric and the shear strain.
template <int D>
void measures(const Matrix<D>& F, StrainConvention convention, Matrix<D>& E, double& volumetric, double& shear) {
  E = F.transpose() * F - Matrix<D>::Identity();
  if (convention == StrainConvention::Ovito) {
    E *= 0.5;
    volumetric = E.trace() / D;
    const double xy = E(0, 0) - E(1, 1);
    if constexpr (D == 3) {
      const double xz = E(0, 0) - E(2, 2), yz = E(1, 1) - E(2, 2);
      shear =
          std::sqrt(E(0, 1) * E(0, 1) + E(0, 2) * E(0, 2) + E(1, 2) * E(1, 2) + (xy * xy + xz * xz + yz * yz) / 6.0);
    } else {
      shear = std::sqrt(E(0, 1) * E(0, 1) + xy * xy / 2.0);
    }
  } else {
    volumetric = E.trace() / D;
    const Matrix<D> deviator = E - volumetric * Matrix<D>::Identity();
    shear = std::sqrt(0.5 * deviator.squaredNorm());
  }
}

// Kept from frame to frame, so that a run's frames allocate little after the first.
struct Buffers {
  NeighbourSearch search;
  std::vector<PairVectors> pairs;
  std::vector<std::int64_t> row_in_reference, row_now, count;
};

}  // namespace

// The grains followed from one frame that may be a reference: its tracker, and that frame then.
struct Window {
  std::int64_t start = 0, last = 0;  // the reference frame's index, and the last frame's followed
  GrainTracker tracker;
  Snapshot reference;
};

struct AtomicStrain::Workspace {
  std::deque<Window> windows;  // by start
  Buffers buffers;
};

AtomicStrain::~AtomicStrain() = default;
AtomicStrain::AtomicStrain(AtomicStrain&&) noexcept = default;
AtomicStrain& AtomicStrain::operator=(AtomicStrain&&) noexcept = default;

AtomicStrain::AtomicStrain(StrainOptions options, StrainReference reference, GrainTracker::Options tracking)
    : options_(options), reference_(reference), tracking_(tracking), work_(std::make_unique<Workspace>()) {
  if (reference_.frame) {
    if (*reference_.frame < 0) throw Error("the reference frame's index must not be negative");
  } else if (reference_.lag < 1) {
    throw Error("the lag must be at least one frame");
  }
  if (options_.min_neighbours < 0) throw Error("min_neighbours must not be negative");
  if (!(options_.min_eigen_ratio >= 0.0 && options_.min_eigen_ratio < 1.0)) {
    throw Error("min_eigen_ratio must be in [0, 1)");
  }
  if (!(options_.cutoff >= 0.0 && std::isfinite(options_.cutoff))) throw Error("the neighbour cutoff must be positive");
  if (!(options_.diameter >= 0.0 && std::isfinite(options_.diameter))) throw Error("the diameter must be positive");
}

namespace {

template <int D>
StrainCounts strain_columns(Frame& frame, const Snapshot& ref, const Snapshot& now, std::size_t grains,
                            const StrainOptions& o, double cutoff, Buffers& buffers) {
  auto& [search, vectors, row_in_reference, row_now, count] = buffers;
  using Vector = Eigen::Matrix<double, D, 1>;
  StrainCounts counts;
  counts.grains = frame.size();
  counts.cutoff = cutoff;
  row_in_reference.assign(grains, kNotFollowed);
  row_now.assign(grains, kNotFollowed);
  for (std::size_t r = 0; r < ref.grain.size(); ++r) {
    if (ref.grain[r] != kNotFollowed)
      row_in_reference[static_cast<std::size_t>(ref.grain[r])] = static_cast<std::int64_t>(r);
  }
  for (std::size_t r = 0; r < now.grain.size(); ++r) {
    if (now.grain[r] != kNotFollowed) row_now[static_cast<std::size_t>(now.grain[r])] = static_cast<std::int64_t>(r);
  }
  const bool in_reference = o.convention == StrainConvention::Ovito;
  const Snapshot& found_in = in_reference ? ref : now;
  const Vec3 image_travel{now.image_travel[0] - ref.image_travel[0], now.image_travel[1] - ref.image_travel[1],
                          now.image_travel[2] - ref.image_travel[2]};

  // The motion of the grain at a reference row r (now at row c): the tracker's displacement
  // follows the grain of the first frame, crossings images of b from the row then.
  const auto motion = [&](std::size_t r, std::size_t c, int a) {
    return now.travel[c][a] - ref.travel[r][a] - static_cast<double>(ref.crossings[r]) * image_travel[a];
  };
  const auto pairs = search.find(found_in.box, D, found_in.x, found_in.y, found_in.z, cutoff);
  vectors.clear();
  vectors.reserve(pairs.size());
  count.assign(found_in.grain.size(), 0);
  std::vector<Matrix<D>> V(found_in.grain.size(), Matrix<D>::Zero()), W(found_in.grain.size(), Matrix<D>::Zero());
  for (const NeighbourPair& p : pairs) {
    const auto gi = found_in.grain[p.i], gj = found_in.grain[p.j];
    const auto& other_rows = in_reference ? row_now : row_in_reference;
    if (gi == kNotFollowed || gj == kNotFollowed || other_rows[static_cast<std::size_t>(gi)] == kNotFollowed ||
        other_rows[static_cast<std::size_t>(gj)] == kNotFollowed) {
      ++counts.lost_pairs;
      continue;
    }
    const auto oi = static_cast<std::size_t>(other_rows[static_cast<std::size_t>(gi)]);
    const auto oj = static_cast<std::size_t>(other_rows[static_cast<std::size_t>(gj)]);
    const std::size_t ri = in_reference ? p.i : oi, rj = in_reference ? p.j : oj;
    const std::size_t ci = in_reference ? oi : p.i, cj = in_reference ? oj : p.j;
    // A pair found now sees j through image_b images of b from the rows now; the grains at the
    // reference rows are (crossings now - crossings then) images from those rows.
    const std::int64_t turns_i = now.crossings[ci] - ref.crossings[ri], turns_j = now.crossings[cj] - ref.crossings[rj];
    const double images = in_reference ? p.image_b : static_cast<double>(p.image_b - turns_j + turns_i);
    Vec3 shift;
    for (int a = 0; a < 3; ++a) shift[a] = motion(rj, cj, a) - motion(ri, ci, a) + images * image_travel[a];
    PairVectors v{p.i, p.j, p.dr, p.dr};
    for (int a = 0; a < 3; ++a) {
      if (in_reference) {
        v.d[a] += shift[a];
      } else {
        v.d0[a] -= shift[a];
      }
    }
    Vector d0, d;
    for (int a = 0; a < D; ++a) d0[a] = v.d0[a], d[a] = v.d[a];
    // d0 d0^T and d d0^T do not change when both vectors flip: a pair adds the same to both grains.
    const Matrix<D> vv = d0 * d0.transpose(), wv = d * d0.transpose();
    V[p.i] += vv;
    V[p.j] += vv;
    W[p.i] += wv;
    W[p.j] += wv;
    ++count[p.i];
    ++count[p.j];
    vectors.push_back(v);
  }

  const std::size_t min_neighbours = o.min_neighbours > 0 ? static_cast<std::size_t>(o.min_neighbours) : D;
  std::vector<char> valid(found_in.grain.size(), 0);
  std::vector<Matrix<D>> F(found_in.grain.size());
  std::size_t too_few = 0, singular = 0;
  for (std::size_t s = 0; s < found_in.grain.size(); ++s) {
    if (found_in.grain[s] == kNotFollowed) continue;
    if (in_reference && row_now[static_cast<std::size_t>(found_in.grain[s])] == kNotFollowed) continue;
    if (!in_reference && row_in_reference[static_cast<std::size_t>(found_in.grain[s])] == kNotFollowed) continue;
    if (static_cast<std::size_t>(count[s]) < min_neighbours) {
      ++too_few;
      continue;
    }
    const auto [smallest, largest] = eigen_range<D>(V[s]);
    if (!(smallest > o.min_eigen_ratio * largest)) {
      ++singular;
      continue;
    }
    F[s] = W[s] * V[s].inverse();
    valid[s] = 1;
  }
  counts.too_few_neighbours = too_few;
  counts.near_singular = singular;

  std::vector<double> d2min(found_in.grain.size(), 0.0);
  for (const PairVectors& v : vectors) {
    Vector d0, d;
    for (int a = 0; a < D; ++a) d0[a] = v.d0[a], d[a] = v.d[a];
    // From j the pair's vectors are -d0 and -d: the same residual's length.
    if (valid[v.i]) d2min[v.i] += (d - F[v.i] * d0).squaredNorm();
    if (valid[v.j]) d2min[v.j] += (d - F[v.j] * d0).squaredNorm();
  }

  // The columns, on the rows of the frame now.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = frame.size();
  auto D2 = frame.add_real("D2min");
  auto shear = frame.add_real("shear_strain");
  auto volumetric = frame.add_real("volumetric_strain");
  std::vector<std::span<double>> Fc, Ec;
  std::vector<std::pair<int, int>> e_entries;
  for (int a = 0; a < D; ++a) {
    for (int b = 0; b < D; ++b) Fc.push_back(frame.add_real(std::string("F") + kAxes[a] + kAxes[b]));
  }
  for (int a = 0; a < D; ++a) e_entries.push_back({a, a});
  for (int a = 0; a < D; ++a) {
    for (int b = a + 1; b < D; ++b) e_entries.push_back({a, b});
  }
  for (const auto& [a, b] : e_entries) Ec.push_back(frame.add_real(std::string("E") + kAxes[a] + kAxes[b]));
  auto neighbours = frame.add_integer("strain_neighbours");
  for (std::size_t c = 0; c < n; ++c) {
    D2[c] = shear[c] = volumetric[c] = nan;
    for (auto& col : Fc) col[c] = nan;
    for (auto& col : Ec) col[c] = nan;
    neighbours[c] = 0;
  }
  std::size_t without_reference = 0;
  for (std::size_t c = 0; c < n; ++c) {
    const auto g = now.grain[c];
    if (g == kNotFollowed || row_in_reference[static_cast<std::size_t>(g)] == kNotFollowed) ++without_reference;
  }
  counts.without_reference = without_reference;
  for (std::size_t s = 0; s < found_in.grain.size(); ++s) {
    const auto g = found_in.grain[s];
    if (g == kNotFollowed) continue;
    const auto c = in_reference ? row_now[static_cast<std::size_t>(g)] : static_cast<std::int64_t>(s);
    if (c == kNotFollowed) continue;
    const auto row = static_cast<std::size_t>(c);
    neighbours[row] = count[s];
    if (!valid[s]) continue;
    Matrix<D> E;
    double vol = 0.0, sh = 0.0;
    measures<D>(F[s], o.convention, E, vol, sh);
    D2[row] = o.convention == StrainConvention::Lammps ? d2min[s] / static_cast<double>(count[s]) : d2min[s];
    shear[row] = sh;
    volumetric[row] = vol;
    for (int a = 0; a < D; ++a) {
      for (int b = 0; b < D; ++b) Fc[static_cast<std::size_t>(a * D + b)][row] = F[s](a, b);
    }
    for (std::size_t k = 0; k < e_entries.size(); ++k) Ec[k][row] = E(e_entries[k].first, e_entries[k].second);
  }
  return counts;
}

}  // namespace

std::optional<StrainCounts> AtomicStrain::add(Frame& frame) { return add(frame, next_index_, true); }

std::optional<StrainCounts> AtomicStrain::add(Frame& frame, std::int64_t index, bool measure) {
  if (index < next_index_) {
    throw Error("frame " + std::to_string(index) + " comes after frame " + std::to_string(next_index_ - 1));
  }
  next_index_ = index + 1;
  Workspace& w = *work_;
  const bool fixed = reference_.frame.has_value();
  const std::int64_t ref_index = fixed ? *reference_.frame : index - reference_.lag;
  if (fixed && index < *reference_.frame) return std::nullopt;
  // A window a frame is missing from can measure nothing after it; one past the lag, nothing.
  std::erase_if(w.windows, [&](const Window& x) { return x.last != index - 1 || (!fixed && x.start < ref_index); });
  for (Window& x : w.windows) {
    x.tracker.add(frame);
    x.last = index;
  }
  if (!fixed || index == *reference_.frame) {
    Window& x = w.windows.emplace_back(Window{index, index, GrainTracker(tracking_), {}});
    x.tracker.add(frame);
    x.reference = snapshot_of(frame, index, x.tracker);
  }
  for (const Window& x : w.windows) {
    for (const auto& note : x.tracker.notes()) {
      if (std::find(notes_.begin(), notes_.end(), note) == notes_.end()) notes_.push_back(note);
    }
  }
  if (!measure || ref_index < 0) return std::nullopt;
  const auto from =
      std::find_if(w.windows.begin(), w.windows.end(), [&](const Window& x) { return x.start == ref_index; });
  if (from == w.windows.end()) {
    throw Error("frame " + std::to_string(ref_index) + ", its reference, or a frame after it was not given");
  }
  const Snapshot& ref = from->reference;
  const Snapshot now = snapshot_of(frame, index, from->tracker);
  double cutoff = options_.cutoff;
  if (cutoff == 0.0 && options_.diameter > 0.0) cutoff = 2.0 * options_.diameter;
  if (cutoff == 0.0) {
    if (!ref.diameter) {
      throw Error(
          "the reference frame has no radius column nor mean_diameter metadata: give the cutoff or the diameter");
    }
    cutoff = 2.0 * *ref.diameter;
  }
  const std::size_t grains = from->tracker.ids().size();
  const StrainCounts counts = frame.dim == 2 ? strain_columns<2>(frame, ref, now, grains, options_, cutoff, w.buffers)
                                             : strain_columns<3>(frame, ref, now, grains, options_, cutoff, w.buffers);
  if (!fixed) w.windows.erase(from);  // (no later frame is measured against it)
  return counts;
}

}  // namespace kin
