#include "kin/sim/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "kin/error.hpp"
#include "kin/neighbours.hpp"

// The loops of a step are built twice, for x86-64-v3 (AVX2) and for the generic x86-64, and
// the loader picks the one the CPU runs: the AVX encodings alone (three operands, no FMA)
// made a step a tenth faster. Without contraction (-ffp-contract=off, kin_sim's CMakeLists)
// both give the same bits: a run's frames do not depend on the machine's instruction set
// (tests/sim/instruction_sets_test.sh builds the generic loops alone, KIN_GENERIC_LOOPS_ONLY).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(KIN_GENERIC_LOOPS_ONLY)
#define KIN_HOT_LOOP __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define KIN_HOT_LOOP
#endif

namespace kin::sim {

namespace {

// Sums go in a fixed number of chunks, each summed in order, then the chunks in order: the
// same bits whatever the number of threads.
constexpr int kChunks = 64;
// The force loop's parts (see compute_forces): at most this many threads share it.
constexpr int kForceParts = 4;
static_assert(kChunks % kForceParts == 0);

// The chunks' sums added in order.
Stress sum_in_order(const std::array<Stress, kChunks>& chunks) {
  Stress total;
  for (const Stress& s : chunks) {
    total.xx += s.xx;
    total.yy += s.yy;
    total.xy += s.xy;
    total.modulus_yy += s.modulus_yy;
    total.contacts += s.contacts;
  }
  return total;
}

// How long the pressure control remembers the stiffest the packing has been, in units of tau.
constexpr double kPaceMemory = 30.0;

// A velocity at t from the one the kick left at t - dt/2 (h = dt/2): the forces of the last
// step predict the half kick to come.
double at_t(double v, double force, double inverse_inertia, double h) { return v + h * force * inverse_inertia; }

// Sums add(s, k) over k in [0, n) in the chunks.
template <class Add>
KIN_HOT_LOOP Stress chunked_sum(std::size_t n, Add add) {
  std::array<Stress, kChunks> part{};
#pragma omp parallel for schedule(static)
  for (int c = 0; c < kChunks; ++c) {
    const std::size_t begin = n * static_cast<std::size_t>(c) / kChunks;
    const std::size_t end = n * static_cast<std::size_t>(c + 1) / kChunks;
    Stress local;  // a local the compiler can keep in registers
    for (std::size_t k = begin; k < end; ++k) add(local, k);
    part[static_cast<std::size_t>(c)] = local;
  }
  return sum_in_order(part);
}

}  // namespace

Simulation::Simulation(const Box& box, Particles particles, const SimulationOptions& options)
    : box_(box), p_(std::move(particles)), options_(options) {
  if (p_.size() < 2) throw Error("a simulation needs at least two grains");
  if (p_.size() >= (std::size_t{1} << 31)) throw Error("too many grains");
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!(p_.radius[i] > 0.0) || !(p_.mass[i] > 0.0)) throw Error("grain radii and masses must be positive");
  }
  const ContactLaw& law = options_.law;
  if (!(law.normal_stiffness > 0.0)) throw Error("the normal stiffness must be positive");
  if (!(law.restitution > 0.0 && law.restitution <= 1.0)) throw Error("the restitution coefficient must be in (0, 1]");
  if (!(law.friction >= 0.0)) throw Error("the friction coefficient must not be negative");
  if (!(options_.time_step_fraction > 0.0 && options_.time_step_fraction <= 0.2)) {
    throw Error("the time step must be a fraction of the contact time in (0, 0.2]");
  }
  if (!(options_.skin > 0.0)) throw Error("the Verlet skin must be positive");
  if (options_.control_pressure && !(options_.pressure > 0.0)) throw Error("the pressure must be positive");
  box_.set_shear(options_.shear_rate);
  set_time_scales();
  const std::size_t n = p_.size();
  fx_.assign(n, 0.0);
  fy_.assign(n, 0.0);
  torque_.assign(n, 0.0);
  rebuild();
  predict_state();
  compute_forces();
  // The kinetic part of the initial stress: a kick of zero length.
  const double dt = dt_;
  dt_ = 0.0;
  kick_and_measure();
  dt_ = dt;
}

void Simulation::set_time_scales() {
  double m_min = std::numeric_limits<double>::infinity(), m_sum = 0.0;
  max_radius_ = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    m_min = std::min(m_min, p_.mass[i]);
    m_sum += p_.mass[i];
    max_radius_ = std::max(max_radius_, p_.radius[i]);
  }
  const double m_mean = m_sum / static_cast<double>(p_.size());
  inv_mass_.resize(p_.size());
  inv_inertia_.resize(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) {
    inv_mass_[i] = 1.0 / p_.mass[i];
    inv_inertia_[i] = 1.0 / p_.inertia[i];
  }
  min_mass_ = m_min;
  if (!(dt_ > 0.0)) dt_ = options_.time_step_fraction * options_.law.contact_time(0.5 * m_min);
  tau_ = options_.pressure_time_contacts * options_.law.contact_time(0.5 * m_mean);
}

std::size_t Simulation::index_of(std::int64_t id) const {
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.id[i] == id) return i;
  }
  throw Error("no grain with id " + std::to_string(id));
}

void Simulation::set_time_step(double dt) {
  const double stable = options_.time_step_fraction * options_.law.contact_time(0.5 * min_mass_);
  if (!(dt > 0.0 && dt <= stable * (1.0 + 1e-12))) {
    throw Error("time step " + std::to_string(dt) + " exceeds the stable " + std::to_string(stable));
  }
  dt_ = dt;
}

void Simulation::step() {
  const double ratio = move_box();
  const double max_d2 = kick_and_drift(ratio);
  if (needs_rebuild(max_d2)) {
    rebuild();
    predict_state();
  }
  compute_forces();
  kick_and_measure();
  stress_sum_.xx += stress_.xx;
  stress_sum_.yy += stress_.yy;
  stress_sum_.xy += stress_.xy;
  stress_sum_.modulus_yy += stress_.modulus_yy;
  stress_sum_.contacts += stress_.contacts;
  ++stress_samples_;
  time_ += dt_;
  ++steps_;
}

void Simulation::reset_stress_sum() {
  stress_sum_ = Stress{};
  stress_samples_ = 0;
}

Simulation::GrainState Simulation::predicted(std::size_t i) const {
  // Velocities at t, not at t - dt/2 where the kick left them: the dashpot and the tangential
  // spring would otherwise lag half a step (a first-order error in the restitution); the
  // forces of the last step predict the half kick to come.
  const double h = 0.5 * dt_;
  return {p_.x[i],
          p_.y[i],
          at_t(p_.vx[i], fx_[i], inv_mass_[i], h),
          at_t(p_.vy[i], fy_[i], inv_mass_[i], h),
          at_t(p_.omega[i], torque_[i], inv_inertia_[i], h) * p_.radius[i],
          p_.radius[i]};
}

void Simulation::predict_state() {
  state_.resize(p_.size());
  double max_speed2 = 0.0;
  const auto n = static_cast<std::int64_t>(p_.size());
#pragma omp parallel for schedule(static) reduction(max : max_speed2)
  for (std::int64_t k = 0; k < n; ++k) {
    const GrainState& q = state_[static_cast<std::size_t>(k)] = predicted(static_cast<std::size_t>(k));
    max_speed2 = std::max(max_speed2, q.vx * q.vx + q.vy * q.vy);
  }
  max_speed2_ = max_speed2;
}

KIN_HOT_LOOP double Simulation::kick_and_drift(double ratio) {
  // One pass over the grains: half kick, drift, the pressure control's rescaling of y about
  // the box centre, the grain's state for the force loop, and how far it strayed from the
  // affine map of the box since the last list rebuild.
  const double h = 0.5 * dt_, dt = dt_;
  const double gdot = options_.shear_rate;
  const double yc = box_.lo[1] + 0.5 * box_.length(1);
  const double shear = tilt_since_build_ / height0_;
  const double dilation = height_ratio_since_build_ - 1.0;
  const double yc0 = y0_centre_;
  state_.resize(p_.size());
  double max_d2 = 0.0, max_speed2 = 0.0;
  const auto n = static_cast<std::int64_t>(p_.size());
  // Plain pointers, none aliasing another: the loop then reads each array once per grain
  // rather than after every store (a fifth of a step went to this loop before).
  double* __restrict x = p_.x.data();
  double* __restrict y = p_.y.data();
  double* __restrict vx = p_.vx.data();
  double* __restrict vy = p_.vy.data();
  double* __restrict omega = p_.omega.data();
  const double* __restrict radius = p_.radius.data();
  const double* __restrict fx = fx_.data();
  const double* __restrict fy = fy_.data();
  const double* __restrict torque = torque_.data();
  const double* __restrict inv_mass = inv_mass_.data();
  const double* __restrict inv_inertia = inv_inertia_.data();
  const double* __restrict x0 = x0_.data();
  const double* __restrict y0 = y0_.data();
  GrainState* __restrict state = state_.data();
#pragma omp parallel for schedule(static) reduction(max : max_d2, max_speed2)
  for (std::int64_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    vx[i] += fx[i] * inv_mass[i] * h;
    vy[i] += fy[i] * inv_mass[i] * h;
    omega[i] += torque[i] * inv_inertia[i] * h;
    x[i] += vx[i] * dt;
    // The rescaling moves a grain across the shear flow: its vx moves with the flow there, so
    // that the velocity about the flow is what it was (else compacting a loose packing would
    // leave a velocity profile steeper than gdot, which takes hundreds of strains to relax in
    // a tall box, the boundary slipping meanwhile).
    const double drifted = y[i] + vy[i] * dt;
    y[i] = yc + (drifted - yc) * ratio;
    vx[i] += gdot * (y[i] - drifted);
    // predicted(i), from the local pointers (calling it here, through p_, cost the whole
    // step a sixth more instructions under callgrind).
    const GrainState q{x[i],
                       y[i],
                       at_t(vx[i], fx[i], inv_mass[i], h),
                       at_t(vy[i], fy[i], inv_mass[i], h),
                       at_t(omega[i], torque[i], inv_inertia[i], h) * radius[i],
                       radius[i]};
    state[i] = q;
    max_speed2 = std::max(max_speed2, q.vx * q.vx + q.vy * q.vy);
    const double ay = y0[i] - yc0;
    const double dx = x[i] - x0[i] - shear * ay;
    const double dy = y[i] - y0[i] - dilation * ay;
    max_d2 = std::max(max_d2, dx * dx + dy * dy);
  }
  max_speed2_ = max_speed2;
  return max_d2;
}

void Simulation::kick_and_measure() {
  // The second half kick, and the kinetic part of the stress with the velocities it leaves.
  const double h = 0.5 * dt_;
  const double gdot = options_.shear_rate;
  const double yc = box_.lo[1] + 0.5 * box_.length(1);
  const Stress kinetic = chunked_sum(p_.size(), [&](Stress& s, std::size_t i) {
    p_.vx[i] += fx_[i] * inv_mass_[i] * h;
    p_.vy[i] += fy_[i] * inv_mass_[i] * h;
    p_.omega[i] += torque_[i] * inv_inertia_[i] * h;
    const double u = p_.vx[i] - gdot * (p_.y[i] - yc);
    const double v = p_.vy[i];
    s.xx += p_.mass[i] * u * u;
    s.yy += p_.mass[i] * v * v;
    s.xy += p_.mass[i] * u * v;
  });
  const double area = box_.length(0) * box_.length(1);
  stress_.xx += kinetic.xx / area;
  stress_.yy += kinetic.yy / area;
  stress_.xy += kinetic.xy / area;
}

double Simulation::move_box() {
  // Lees-Edwards: the upper image slides by gdot * H per unit time.
  const double lx = box_.length(0);
  const double dxy = options_.shear_rate * box_.length(1) * dt_;
  box_.xy += dxy;
  tilt_since_build_ += dxy;
  strain_ += options_.shear_rate * dt_;
  if (box_.xy > 0.5 * lx || box_.xy < -0.5 * lx) {
    box_.xy -= std::copysign(lx, box_.xy);
    flipped_ = true;
  }
  if (!options_.control_pressure) return 1.0;
  const double P = options_.pressure;
  // The contact stiffness overstates a loose packing's (its contacts do not yet span the
  // box), so it counts in proportion to how close the pressure is to P, from a tenth up.
  // The stiffness that sets the pace is the running maximum of the current one (smoothed
  // over 2 tau), forgotten over 30 tau: it follows a packing from loose to dense at once, so
  // the control stays stable, and then holds nearly still. A pace that rose and fell with
  // sigma_yy would bias the mean stress (the mean of sigma_yy - P over a time T is
  // tau S (ln H(T) - ln H(0)) / T when S is constant, which vanishes as T grows; not so when
  // S and sigma_yy fluctuate together).
  const double weight = std::clamp(stress_.yy / P, 0.1, 1.0);
  const double stiffness = weight * stress_.modulus_yy + P;
  smoothed_stiffness_ = smoothed_stiffness_ > 0.0
                            ? smoothed_stiffness_ + (stiffness - smoothed_stiffness_) * dt_ / (2.0 * tau_)
                            : stiffness;
  pace_stiffness_ = std::max(pace_stiffness_ * (1.0 - dt_ / (kPaceMemory * tau_)), smoothed_stiffness_);
  const double rate = (stress_.yy - P) / (tau_ * pace_stiffness_);
  const double ratio = 1.0 + rate * dt_;
  const double yc = box_.lo[1] + 0.5 * box_.length(1);
  box_.lengths[1] *= ratio;
  box_.lo[1] = yc - 0.5 * box_.length(1);
  height_ratio_since_build_ *= ratio;
  return ratio;  // the grains' y follow in kick_and_drift
}

bool Simulation::needs_rebuild(double max_d2) const {
  if (flipped_) return true;
  // Two grains may have closed in by twice the largest displacement away from the affine map
  // of the box since the last build, plus the affine map's own change of a separation (at
  // most its norm times the largest separation that can come into contact).
  const double shear = tilt_since_build_ / height0_;
  const double dilation = height_ratio_since_build_ - 1.0;
  const double affine = (std::abs(shear) + std::abs(dilation)) * (2.0 * max_radius_ + options_.skin);
  return 2.0 * std::sqrt(max_d2) + affine > 0.9 * options_.skin;
}

void Simulation::sort_spatially() {
  // Grains in the order of cells about the contact reach across (rows of cells along x), so
  // that the grains of a pair, and the pairs of a grain, sit close in memory. Stable: grains
  // of a cell keep their order, so the result depends on the state alone.
  const std::size_t n = p_.size();
  const double cell = 2.0 * max_radius_ + options_.skin;
  const int cx = std::max(1, static_cast<int>(box_.length(0) / cell));
  const int cy = std::max(1, static_cast<int>(box_.length(1) / cell));
  std::vector<std::uint32_t> key(n), start(static_cast<std::size_t>(cx) * cy + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 f = box_.to_fractional({p_.x[i], p_.y[i], 0.0});
    const int gx = std::clamp(static_cast<int>(f[0] * cx), 0, cx - 1);
    const int gy = std::clamp(static_cast<int>(f[1] * cy), 0, cy - 1);
    key[i] = static_cast<std::uint32_t>(gy * cx + gx);
    ++start[key[i] + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<std::uint32_t> order(n), place(n);  // order: new -> old; place: old -> new
  for (std::size_t i = 0; i < n; ++i) {
    place[i] = start[key[i]]++;
    order[place[i]] = static_cast<std::uint32_t>(i);
  }
  auto permute = [&](auto& v) {
    auto old = v;
    for (std::size_t k = 0; k < n; ++k) v[k] = old[order[k]];
  };
  for (auto* v : {&p_.x, &p_.y, &p_.vx, &p_.vy, &p_.omega, &p_.radius, &p_.mass, &p_.inertia, &fx_, &fy_, &torque_,
                  &inv_mass_, &inv_inertia_}) {
    permute(*v);
  }
  permute(p_.id);
  // Contacts follow their grains; a pair whose grains swap places turns its tangent t = z x n
  // round, so its spring elongation changes sign.
  for (Contact& c : contacts_) {
    std::uint32_t i = place[c.i], j = place[c.j];
    if (i > j) {
      std::swap(i, j);
      c.tangential = -c.tangential;
    }
    c.i = i;
    c.j = j;
  }
}

void Simulation::rebuild() {
  const std::size_t n = p_.size();
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 r{p_.x[i], p_.y[i], box_.centre()[2]};
    box_.wrap(r, p_.vx[i]);
    p_.x[i] = r[0];
    p_.y[i] = r[1];
  }
  sort_spatially();
  const double reach = 2.0 * max_radius_ + options_.skin;
  std::span<const NeighbourPair> found;
  try {
    found = search_.find(box_, 2, p_.x, p_.y, {}, reach);
  } catch (const Error&) {
    throw Error("the box (" + std::to_string(box_.length(0)) + " x " + std::to_string(box_.length(1)) +
                ") is too small for grains of radius up to " + std::to_string(max_radius_) +
                ": it must be over twice the contact reach " + std::to_string(reach) + " across");
  }

  // The old contacts by their first grain, to carry their histories over (by grain pair: a
  // pair has one image in reach, the box being more than twice the reach across).
  std::vector<std::uint32_t> old_start(n + 1, 0);
  for (const Contact& c : contacts_) ++old_start[c.i + 1];
  for (std::size_t i = 0; i < n; ++i) old_start[i + 1] += old_start[i];
  std::vector<std::pair<std::uint32_t, double>> old(contacts_.size());
  {
    std::vector<std::uint32_t> fill(old_start.begin(), old_start.end() - 1);
    for (const Contact& c : contacts_) old[fill[c.i]++] = {c.j, c.tangential};
  }

  std::vector<Contact> next;
  next.reserve(found.size());
  const ContactLaw& law = options_.law;
  for (const NeighbourPair& f : found) {
    const double reach_ij = p_.radius[f.i] + p_.radius[f.j] + options_.skin;
    if (f.dr[0] * f.dr[0] + f.dr[1] * f.dr[1] >= reach_ij * reach_ij) continue;
    // dr = x_j - x_i + image_a Lx + image_b xy along x; the grains are wrapped, so image_b is
    // the pair's whole b shift and image_a follows.
    const double shift_a = f.dr[0] - (p_.x[f.j] - p_.x[f.i]) - box_.image_shift_x(0, f.image_b);
    const int image_a = static_cast<int>(std::nearbyint(shift_a / box_.length(0)));
    const double m = p_.mass[f.i] * p_.mass[f.j] / (p_.mass[f.i] + p_.mass[f.j]);
    double tangential = 0.0;
    for (std::uint32_t e = old_start[f.i]; e < old_start[f.i + 1]; ++e) {
      if (old[e].first == f.j) tangential = old[e].second;
    }
    next.push_back({f.i, f.j, image_a, f.image_b, law.normal_damping(m), tangential});
  }
  // In each of the force loop's parts, the pairs in contact first, the others after, each in
  // the list's order: whether a pair touches changes over tens of steps, so the loop's branch
  // on it then follows a pattern (in the list's order it is a coin toss), and the parts keep
  // an even share of the work.
  auto touching = [&](const Contact& c) {
    const double sx = p_.x[c.j] - p_.x[c.i] + box_.image_shift_x(c.image_a, c.image_b);
    const double sy = p_.y[c.j] - p_.y[c.i] + box_.image_shift_y(c.image_b);
    const double reach_ij = p_.radius[c.i] + p_.radius[c.j];
    return sx * sx + sy * sy < reach_ij * reach_ij;
  };
  const std::size_t parts = kForceParts;
  for (std::size_t part = 0; part < parts; ++part) {
    const auto first = next.begin() + static_cast<std::ptrdiff_t>(next.size() * part / parts);
    const auto last = next.begin() + static_cast<std::ptrdiff_t>(next.size() * (part + 1) / parts);
    std::stable_partition(first, last, touching);
  }
  contacts_ = std::move(next);
  index_force_parts();

  x0_ = p_.x;
  y0_ = p_.y;
  y0_centre_ = box_.lo[1] + 0.5 * box_.length(1);
  height0_ = box_.length(1);
  tilt_since_build_ = 0.0;
  height_ratio_since_build_ = 1.0;
  flipped_ = false;
  ++rebuilds_;
}

void Simulation::index_force_parts() {
  const std::size_t n = p_.size();
  const std::size_t parts = kForceParts;
  if (part_fx_.size() != n * (parts - 1)) {
    part_fx_.assign(n * (parts - 1), 0.0);
    part_fy_.assign(n * (parts - 1), 0.0);
    part_torque_.assign(n * (parts - 1), 0.0);
  }
  // The grains each part after the first reaches, in order: the grains are in spatial order
  // and so are the pairs, so a part reaches a slab of the box, a fraction of the grains.
  std::vector<char> reached(n);
  part_grains_.resize(parts - 1);
  for (std::size_t part = 1; part < parts; ++part) {
    std::fill(reached.begin(), reached.end(), 0);
    const std::size_t first = contacts_.size() * part / parts, last = contacts_.size() * (part + 1) / parts;
    for (std::size_t k = first; k < last; ++k) reached[contacts_[k].i] = reached[contacts_[k].j] = 1;
    auto& grains = part_grains_[part - 1];
    grains.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (reached[i]) grains.push_back(static_cast<std::uint32_t>(i));
    }
  }
}

KIN_HOT_LOOP void Simulation::compute_forces() {
  const ContactLaw& law = options_.law;
  const double kn = law.normal_stiffness, kt = law.tangential_stiffness(), mu = law.friction;
  const bool cap_magnitude = law.friction_cap == FrictionCap::magnitude;
  const Box box = box_;  // a copy the pair loop captures: its images stay in registers
  const double image_vx = box.shear_velocity();
  const double dt = dt_, half_dt = 0.5 * dt;

  // No pair can close a gap wider than this within half a step.
  const double max_window = half_dt * (2.0 * std::sqrt(max_speed2_) + std::abs(image_vx));
  const GrainState* state = state_.data();
  Contact* contacts = contacts_.data();

  // Each pair once: the force on j (on i it is opposite) and the torque on each grain, handed
  // to `apply` unless the disks are apart; the contact part of the stress. Captured by value:
  // the loop then keeps them in registers.
  auto pair = [=](Stress& s, std::size_t k, auto&& apply) {
    Contact& c = contacts[k];
    const GrainState& a = state[c.i];
    const GrainState& b = state[c.j];
    const double sx = b.x - a.x + box.image_shift_x(c.image_a, c.image_b);
    const double sy = b.y - a.y + box.image_shift_y(c.image_b);
    const double reach = a.radius + b.radius;
    const double d2 = sx * sx + sy * sy;
    const double outer = reach + max_window;
    if (d2 >= outer * outer) {
      if (c.tangential != 0.0) c.tangential = 0.0;  // no store to a pair long apart
      return;
    }
    const double dvx = b.vx + box.image_vx(c.image_b) - a.vx;
    const double dvy = b.vy - a.vy;
    // The force at t stands for the impulse over the step around t (velocity Verlet), so the
    // contact is weighed by the part of that window in which the disks overlap, the overlap
    // taken linear in time over it: without this the dashpot's jump at the start and end of a
    // contact makes the restitution coefficient depend on where a contact falls between steps,
    // by an error of order zeta omega dt (half a percent at dt = t_c / 50).
    const double dist = std::sqrt(d2);
    const double inv_dist = 1.0 / dist;
    const double nx = sx * inv_dist, ny = sy * inv_dist;
    const double tx = -ny, ty = nx;
    const double overlap = reach - dist;
    const double vn = dvx * nx + dvy * ny;
    const double half = 0.5 * std::abs(vn) * dt;  // how much the overlap changes over half a step
    if (overlap <= -half) {                       // the window holds no overlap
      c.tangential = 0.0;
      return;
    }
    double fn = kn * overlap - c.damping * vn;
    if (overlap < half) [[unlikely]] {  // a contact that starts or ends within the window
      // Mean of max(0, overlap) over the window, and the fraction of it in contact.
      const double inside = overlap + half;
      fn = kn * inside * inside / (4.0 * half) - c.damping * vn * inside / (2.0 * half);
    }
    const double vt = dvx * tx + dvy * ty - (a.spin + b.spin);
    c.tangential += vt * dt;
    double ft = -kt * c.tangential;
    const double limit = mu * (cap_magnitude ? std::abs(fn) : std::max(fn, 0.0));
    const bool sliding = std::abs(ft) > limit;  // the spring stretches no further than Coulomb allows
    ft = sliding ? std::copysign(limit, ft) : ft;
    c.tangential = sliding ? -ft / kt : c.tangential;
    const double fx = fn * nx + ft * tx, fy = fn * ny + ft * ty;
    apply(c, PairForce{fx, fy, -a.radius * ft, -b.radius * ft});
    s.xx += sx * fx;
    s.yy += sy * fy;
    s.xy += 0.5 * (sx * fy + sy * fx);
    const bool pressed = overlap > 0.0;
    s.modulus_yy += pressed ? kn * sy * sy * ny * ny : 0.0;
    s.contacts += pressed;
  };
  // The pair list comes in kForceParts fixed parts (kChunks / kForceParts stress chunks each),
  // one thread at a time on each: a part's forces go straight to its grains, in pair order,
  // in force arrays of its own (part 0's are the grains' own); a grain's force is then the sum
  // of its parts' in part order. The same sums for any number of threads, without a per-pair
  // force array to gather.
  const std::size_t n = p_.size();
  const std::size_t pairs = contacts_.size();
  std::array<Stress, kChunks> chunk_stress{};
  constexpr int kChunksPerPart = kChunks / kForceParts;
#pragma omp parallel for schedule(static)
  for (int part = 0; part < kForceParts; ++part) {
    // Parts past the first start from the zeros the sum below leaves them.
    const std::size_t offset = static_cast<std::size_t>(part - 1) * n;
    double* fx = part == 0 ? fx_.data() : part_fx_.data() + offset;
    double* fy = part == 0 ? fy_.data() : part_fy_.data() + offset;
    double* torque = part == 0 ? torque_.data() : part_torque_.data() + offset;
    if (part == 0) {
      std::fill(fx, fx + n, 0.0);
      std::fill(fy, fy + n, 0.0);
      std::fill(torque, torque + n, 0.0);
    }
    auto to_grains = [=](const Contact& c, const PairForce& f) {
      fx[c.i] -= f.fx;
      fy[c.i] -= f.fy;
      torque[c.i] += f.torque_i;
      fx[c.j] += f.fx;
      fy[c.j] += f.fy;
      torque[c.j] += f.torque_j;
    };
    for (int chunk = part * kChunksPerPart; chunk < (part + 1) * kChunksPerPart; ++chunk) {
      Stress local;  // a local the compiler can keep in registers
      const std::size_t end = pairs * static_cast<std::size_t>(chunk + 1) / kChunks;
      for (std::size_t k = pairs * static_cast<std::size_t>(chunk) / kChunks; k < end; ++k) pair(local, k, to_grains);
      chunk_stress[static_cast<std::size_t>(chunk)] = local;
    }
  }
  // Part by part, over the grains it reached (each grain's parts are then added in order),
  // leaving the part's arrays zero for the next step.
  for (std::size_t part = 1; part < static_cast<std::size_t>(kForceParts); ++part) {
    const std::vector<std::uint32_t>& grains = part_grains_[part - 1];
    double* fx = part_fx_.data() + (part - 1) * n;
    double* fy = part_fy_.data() + (part - 1) * n;
    double* torque = part_torque_.data() + (part - 1) * n;
    const auto count = static_cast<std::int64_t>(grains.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t g = 0; g < count; ++g) {
      const std::uint32_t i = grains[static_cast<std::size_t>(g)];
      fx_[i] += fx[i];
      fy_[i] += fy[i];
      torque_[i] += torque[i];
      fx[i] = fy[i] = torque[i] = 0.0;
    }
  }
  const Stress contact_stress = sum_in_order(chunk_stress);
  const double area = box_.length(0) * box_.length(1);
  stress_.xx = contact_stress.xx / area;
  stress_.yy = contact_stress.yy / area;
  stress_.xy = contact_stress.xy / area;
  stress_.modulus_yy = contact_stress.modulus_yy / area;
  stress_.contacts = contact_stress.contacts;
}

}  // namespace kin::sim
