#include "kin/pairs.hpp"

#include <cmath>

#include "kin/grains.hpp"
#include "kin/neighbours.hpp"

namespace kin {

void set_pair_rows(Metadata& meta, const Frame& frame, double cutoff) {
  meta.set("rows", "pairs");
  meta.set("cutoff", cutoff);
  meta.set("pairs_shear_rate", frame.box.sheared ? frame.box.shear_rate : 0.0);
}

PairRows pair_rows(const Frame& frame) {
  PairRows r;
  const auto* rows = frame.meta.find("rows");
  if (rows == nullptr) return r;
  r.rows = *rows;
  if (r.rows == "pairs") {
    const auto* cutoff = frame.meta.find("cutoff");
    const auto* rate = frame.meta.find("pairs_shear_rate");
    r.cutoff = cutoff ? *cutoff : "?";
    r.shear_rate = rate ? *rate : "?";
  }
  return r;
}

Frame pair_frame(const Frame& frame, double cutoff, std::optional<double> diameter) {
  const bool three = frame.dim == 3;
  const auto z = three ? frame.real("z") : std::span<const double>();
  const auto pairs = find_pairs(frame.box, frame.dim, frame.real("x"), frame.real("y"), z, cutoff);
  Frame out;
  out.step = frame.step;
  out.time = frame.time;
  out.box = frame.box;
  out.dim = frame.dim;
  set_pair_rows(out.meta, frame, cutoff);
  const auto d = diameter ? diameter : mean_diameter(frame);
  if (d) out.meta.set("mean_diameter", *d);
  for (const char* key : {"density", "pressure", "inertial_number"}) {
    if (const auto* v = frame.meta.find(key)) out.meta.set(key, *v);
  }
  out.resize(pairs.size());
  auto i = out.add_integer("i"), j = out.add_integer("j");
  auto rx = out.add_real("rx"), ry = out.add_real("ry");
  auto rz = three ? out.add_real("rz") : std::span<double>();
  auto r = out.add_real("r");
  auto dvx = out.add_real("dvx"), dvy = out.add_real("dvy");
  auto dvz = three ? out.add_real("dvz") : std::span<double>();
  const bool ids = frame.has("id");
  const auto id = ids ? frame.integer("id") : std::span<const std::int64_t>();
  const PairVelocities pair_velocity(frame);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto& p = pairs[k];
    const Vec3 dv = pair_velocity(p);
    i[k] = ids ? id[p.i] : static_cast<std::int64_t>(p.i);
    j[k] = ids ? id[p.j] : static_cast<std::int64_t>(p.j);
    rx[k] = p.dr[0];
    ry[k] = p.dr[1];
    if (three) rz[k] = p.dr[2];
    r[k] = std::sqrt(p.dr[0] * p.dr[0] + p.dr[1] * p.dr[1] + p.dr[2] * p.dr[2]);
    dvx[k] = dv[0];
    dvy[k] = dv[1];
    if (three) dvz[k] = dv[2];
  }
  return out;
}

}  // namespace kin
