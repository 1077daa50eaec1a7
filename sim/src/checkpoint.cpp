// Checkpoints: the exact state of a run (doubles bit for bit), so that a restart continues as
// if the run had not stopped. Layout (version 3: version 2's and the friction cap), every number
// a little-endian 64-bit word:
//   "KINCKPT\n", version, payload length, payload, CRC-32 of everything before it.
// The payload holds the run's parameters and counter, the simulation's state field by field
// (codec.hpp), and the caller's extra bytes. A checkpoint of another version, a cut one, or
// one with a single bit changed anywhere is refused.
#include <zlib.h>

#include <algorithm>
#include <istream>
#include <iterator>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "codec.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "kin/sim/plane_shear.hpp"
#include "kin/sim/simulation.hpp"

namespace kin::sim {

namespace {

constexpr std::string_view kMagic("KINCKPT\n", 8);
constexpr std::uint64_t kVersion = 3;
// Beyond this a checkpoint is not one kin-shear wrote (10^8 grains take about 20 GB).
constexpr std::uint64_t kMaxPayload = std::uint64_t{1} << 36;

std::uint64_t checksum(std::string_view bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  while (!bytes.empty()) {
    const auto n = static_cast<uInt>(std::min<std::size_t>(bytes.size(), 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data()), n);
    bytes.remove_prefix(n);
  }
  return crc;
}

void encode(Encoder& e, const Box& b) {
  for (int a = 0; a < 3; ++a) e.f64(b.lo[a]);
  for (int a = 0; a < 3; ++a) e.f64(b.lengths[a]);
  for (const double t : {b.xy, b.xz, b.yz, b.shear_rate}) e.f64(t);
  for (int a = 0; a < 3; ++a) e.boolean(b.periodic[a]);
  e.boolean(b.sheared);
}

Box decode_box(Decoder& d) {
  Box b;
  for (int a = 0; a < 3; ++a) b.lo[a] = d.f64();
  for (int a = 0; a < 3; ++a) b.lengths[a] = d.f64();
  b.xy = d.f64();
  b.xz = d.f64();
  b.yz = d.f64();
  b.shear_rate = d.f64();
  for (int a = 0; a < 3; ++a) b.periodic[a] = d.boolean();
  b.sheared = d.boolean();
  return b;
}

void encode(Encoder& e, const ContactLaw& law) {
  for (const double v : {law.normal_stiffness, law.tangential_ratio, law.friction, law.restitution}) e.f64(v);
  e.boolean(law.friction_cap == FrictionCap::magnitude);
}

ContactLaw decode_law(Decoder& d) {
  ContactLaw law;
  law.normal_stiffness = d.f64();
  law.tangential_ratio = d.f64();
  law.friction = d.f64();
  law.restitution = d.f64();
  law.friction_cap = d.boolean() ? FrictionCap::magnitude : FrictionCap::compressive;
  return law;
}

void encode(Encoder& e, const Stress& s) {
  for (const double v : {s.xx, s.yy, s.xy, s.modulus_yy}) e.f64(v);
  e.u64(s.contacts);
}

Stress decode_stress(Decoder& d) {
  Stress s;
  s.xx = d.f64();
  s.yy = d.f64();
  s.xy = d.f64();
  s.modulus_yy = d.f64();
  s.contacts = static_cast<std::size_t>(d.u64());
  return s;
}

}  // namespace

void Simulation::encode(Encoder& e) const {
  sim::encode(e, box_);
  sim::encode(e, options_.law);
  for (const double v : {options_.shear_rate, options_.time_step_fraction, options_.skin}) e.f64(v);
  e.boolean(options_.control_pressure);
  e.f64(options_.pressure);
  e.f64(options_.pressure_time_contacts);
  for (const auto* v : {&p_.x, &p_.y, &p_.vx, &p_.vy, &p_.omega, &p_.radius, &p_.mass, &p_.inertia}) e.reals(*v);
  e.integers(p_.id);
  // tau comes from the grains' mean mass, a sum whose rounding depends on the grains' order
  // (spatial, changing at every list rebuild): recomputed at a restart it could differ in its
  // last bit, and the box height with it (seen: 36 list rebuilds after a restart).
  for (const double v : {dt_, time_, strain_, tau_}) e.f64(v);
  e.i64(steps_);
  e.i64(rebuilds_);
  for (const auto* v : {&fx_, &fy_, &torque_}) e.reals(*v);
  e.u64(contacts_.size());
  for (const Contact& c : contacts_) {
    e.u64(c.i);
    e.u64(c.j);
    e.i64(c.image_a);
    e.i64(c.image_b);
    e.f64(c.damping);
    e.f64(c.tangential);
  }
  for (const auto* v : {&x0_, &y0_}) e.reals(*v);
  for (const double v : {tilt_since_build_, height_ratio_since_build_, height0_, y0_centre_}) e.f64(v);
  e.boolean(flipped_);
  e.f64(smoothed_stiffness_);
  e.f64(pace_stiffness_);
  sim::encode(e, stress_);
  sim::encode(e, stress_sum_);
  e.i64(stress_samples_);
}

Simulation Simulation::decode(Decoder& d) {
  Simulation s;
  s.box_ = decode_box(d);
  s.options_.law = decode_law(d);
  s.options_.shear_rate = d.f64();
  s.options_.time_step_fraction = d.f64();
  s.options_.skin = d.f64();
  s.options_.control_pressure = d.boolean();
  s.options_.pressure = d.f64();
  s.options_.pressure_time_contacts = d.f64();
  for (auto* v : {&s.p_.x, &s.p_.y, &s.p_.vx, &s.p_.vy, &s.p_.omega, &s.p_.radius, &s.p_.mass, &s.p_.inertia}) {
    *v = d.reals();
  }
  s.p_.id = d.integers();
  s.dt_ = d.f64();
  s.time_ = d.f64();
  s.strain_ = d.f64();
  const double tau = d.f64();
  s.steps_ = d.i64();
  s.rebuilds_ = d.i64();
  for (auto* v : {&s.fx_, &s.fy_, &s.torque_}) *v = d.reals();
  s.contacts_.resize(d.count(48));
  const std::size_t n = s.p_.x.size();
  for (Contact& c : s.contacts_) {
    const auto i = d.u64(), j = d.u64();
    if (i >= n || j >= n) throw Error("checkpoint is corrupt (a contact names no grain)");
    c.i = static_cast<std::uint32_t>(i);
    c.j = static_cast<std::uint32_t>(j);
    c.image_a = static_cast<int>(d.i64());
    c.image_b = static_cast<int>(d.i64());
    c.damping = d.f64();
    c.tangential = d.f64();
  }
  for (auto* v : {&s.x0_, &s.y0_}) *v = d.reals();
  s.tilt_since_build_ = d.f64();
  s.height_ratio_since_build_ = d.f64();
  s.height0_ = d.f64();
  s.y0_centre_ = d.f64();
  s.flipped_ = d.boolean();
  s.smoothed_stiffness_ = d.f64();
  s.pace_stiffness_ = d.f64();
  s.stress_ = decode_stress(d);
  s.stress_sum_ = decode_stress(d);
  s.stress_samples_ = d.i64();
  for (const auto* v : {&s.p_.y, &s.p_.vx, &s.p_.vy, &s.p_.omega, &s.p_.radius, &s.p_.mass, &s.p_.inertia, &s.fx_,
                        &s.fy_, &s.torque_, &s.x0_, &s.y0_}) {
    if (v->size() != n) throw Error("checkpoint is corrupt (arrays of different lengths)");
  }
  if (s.p_.id.size() != n || n < 2) throw Error("checkpoint is corrupt (grain count)");
  for (int a = 0; a < 3; ++a) {
    if (!(s.box_.lengths[a] > 0.0) || !std::isfinite(s.box_.lengths[a])) throw Error("checkpoint is corrupt (box)");
  }
  if (!(s.dt_ > 0.0) || !std::isfinite(s.dt_) || !(tau > 0.0) || !std::isfinite(tau)) {
    throw Error("checkpoint is corrupt (time step)");
  }
  s.set_time_scales();
  s.tau_ = tau;
  s.index_force_parts();  // the parts' grains follow from the pair list
  return s;
}

void PlaneShearRun::save(std::ostream& out, std::string_view extra) const {
  Encoder e;
  const auto& p = parameters_;
  for (const double v : {p.inertial}) e.f64(v);
  e.i64(p.grains);
  for (const double v : {p.length, p.polydispersity, p.preshear, p.strain, p.every}) e.f64(v);
  e.u64(p.seed);
  encode(e, p.law);
  e.f64(p.initial_solid_fraction);
  e.f64(p.time_step_fraction);
  e.i64(intervals_done_);
  sim_.encode(e);
  e.bytes(extra);
  std::string file(kMagic);
  Encoder head;
  head.u64(kVersion);
  head.u64(e.str().size());
  file += head.str();
  file += e.str();
  Encoder tail;
  tail.u64(checksum(file));
  file += tail.str();
  out.write(file.data(), static_cast<std::streamsize>(file.size()));
  if (!out) throw Error("cannot write the checkpoint");
}

PlaneShearRun PlaneShearRun::load(std::istream& in, std::string* extra) {
  std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (file.compare(0, kMagic.size(), kMagic) != 0) throw Error("not a kin-shear checkpoint");
  Decoder head(std::string_view(file).substr(kMagic.size(), 16));
  const auto version = head.u64();
  if (version != kVersion) {
    throw Error("a checkpoint of version " + std::to_string(version) + ", and this kin-shear reads version " +
                std::to_string(kVersion) + ": restart it with the kin-shear that wrote it");
  }
  const auto length = head.u64();
  if (length > kMaxPayload || file.size() != kMagic.size() + 16 + length + 8) {
    throw Error("checkpoint is truncated or has bytes past its end");
  }
  const std::size_t body = kMagic.size() + 16 + static_cast<std::size_t>(length);
  Decoder tail(std::string_view(file).substr(body));
  if (tail.u64() != checksum(std::string_view(file).substr(0, body))) {
    throw Error("checkpoint is damaged (its checksum does not match its contents)");
  }
  Decoder d(std::string_view(file).substr(kMagic.size() + 16, static_cast<std::size_t>(length)));
  PlaneShearParameters p;
  p.inertial = d.f64();
  p.grains = d.i64();
  p.length = d.f64();
  p.polydispersity = d.f64();
  p.preshear = d.f64();
  p.strain = d.f64();
  p.every = d.f64();
  p.seed = d.u64();
  p.law = decode_law(d);
  p.initial_solid_fraction = d.f64();
  p.time_step_fraction = d.f64();
  const std::int64_t done = d.i64();
  p.check();
  PlaneShearRun run(p, Simulation::decode(d));
  std::string kept = d.bytes();
  if (!d.done()) throw Error("checkpoint is corrupt (bytes after its state)");
  if (done < 0 || done > run.intervals_total()) throw Error("checkpoint is corrupt (interval counter)");
  run.intervals_done_ = done;
  if (extra) *extra = std::move(kept);
  return run;
}

std::string FramesRecord::text() const { return "frames " + std::to_string(bytes) + " crc " + std::to_string(crc); }

FramesRecord FramesRecord::parse(std::string_view text) {
  // Exactly four words: "frames", a count, "crc", a count.
  std::vector<std::string_view> words;
  for (std::size_t at = 0; at < text.size();) {
    const auto end = std::min(text.find(' ', at), text.size());
    if (end > at) words.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  const auto number = [&](std::size_t k) -> std::optional<std::uint64_t> {
    const auto v = words.size() == 4 ? parse_int(words[k]) : std::nullopt;
    if (!v || *v < 0) return std::nullopt;
    return static_cast<std::uint64_t>(*v);
  };
  const auto bytes = number(1), crc = number(3);
  if (words.size() != 4 || words[0] != "frames" || words[2] != "crc" || !bytes || !crc) {
    throw Error("not a checkpoint of kin-shear (no record of its frames file)");
  }
  return {*bytes, *crc};
}

}  // namespace kin::sim
