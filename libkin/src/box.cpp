#include "kin/box.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin {

void Box::set_shear(double rate) {
  if (!std::isfinite(rate)) throw Error("the shear rate is " + format_number(rate) + ", not a finite number");
  sheared = true;
  shear_rate = rate;
}

Vec3 Box::centre() const { return from_fractional({0.5, 0.5, 0.5}); }

std::array<Vec3, 3> Box::edges() const {
  return {Vec3{length(0), 0.0, 0.0}, Vec3{xy, length(1), 0.0}, Vec3{xz, yz, length(2)}};
}

Vec3 Box::face_distances(int dim) const {
  const auto e = edges();
  auto cross = [](const Vec3& a, const Vec3& b) {
    return Vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  auto norm = [](const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); };
  if (dim == 2) {
    const double area = length(0) * length(1);
    return {area / std::hypot(e[1][0], e[1][1]), area / length(0), 1.0};
  }
  const double volume = length(0) * length(1) * length(2);
  return {volume / norm(cross(e[1], e[2])), volume / norm(cross(e[0], e[2])), volume / norm(cross(e[0], e[1]))};
}

Vec3 Box::to_fractional(const Vec3& r) const {
  // Back substitution through the upper triangular edge matrix.
  const double dz = r[2] - lo[2];
  const double s2 = dz / length(2);
  const double dy = r[1] - lo[1] - s2 * yz;
  const double s1 = dy / length(1);
  const double dx = r[0] - lo[0] - s1 * xy - s2 * xz;
  return {dx / length(0), s1, s2};
}

Vec3 Box::from_fractional(const Vec3& s) const {
  return {lo[0] + s[0] * length(0) + s[1] * xy + s[2] * xz, lo[1] + s[1] * length(1) + s[2] * yz,
          lo[2] + s[2] * length(2)};
}

Box::Image Box::minimum_image(const Vec3& d) const {
  Vec3 r = d;
  if (periodic[2]) {
    const double n = std::nearbyint(r[2] / length(2));
    r[0] -= n * xz;
    r[1] -= n * yz;
    r[2] -= n * length(2);
  }
  int image_b = 0;
  if (periodic[1]) {
    const double n = std::nearbyint(r[1] / length(1));
    r[0] -= n * xy;
    r[1] -= n * length(1);
    image_b = -static_cast<int>(n);
  }
  if (periodic[0]) r[0] -= std::nearbyint(r[0] / length(0)) * length(0);
  return {r, image_b, image_vx(image_b)};
}

std::array<int, 3> Box::wrap(Vec3& r) const {
  // Fractional coordinates are independent, so one floor each gives the image counts.
  const Vec3 s = to_fractional(r);
  std::array<int, 3> image{0, 0, 0};
  const auto e = edges();
  for (int axis = 0; axis < 3; ++axis) {
    if (!periodic[axis]) continue;
    const double n = std::floor(s[axis]);
    if (n == 0.0) continue;
    for (int c = 0; c < 3; ++c) r[c] -= n * e[axis][c];
    // (A count past int's range, a grain 10^9 boxes away, is no image anyone uses: clamped, not UB.)
    image[axis] = static_cast<int>(std::clamp(n, -2147483648.0, 2147483647.0));
  }
  return image;
}

void Box::wrap(Vec3& r, double& vx) const {
  const auto image = wrap(r);
  vx += image_vx(-image[1]);
}

void Box::wrap_to_cuboid(Vec3& r) const {
  wrap(r);  // z is now in [lo_z, lo_z + Lz): only c moves along z
  if (periodic[1]) {
    const double n = std::floor((r[1] - lo[1]) / length(1));
    r[0] -= n * xy;
    r[1] -= n * length(1);
  }
  if (periodic[0]) r[0] -= std::floor((r[0] - lo[0]) / length(0)) * length(0);
}

void Box::require_xy_shear() const {
  if (!sheared) return;
  // A tilt yz shifts the images across z in y, where a shear along x would move them; a tilt xz
  // with no tilt xy is a shear in xz (LAMMPS's fix deform xz), whose images move across z.
  const char* tilt = yz != 0.0 ? "yz" : xz != 0.0 && xy == 0.0 ? "xz" : nullptr;
  if (tilt == nullptr) return;
  throw Error(std::string("the box is sheared and tilted in ") + tilt +
              ": kin's shear is flow x, gradient y; bring the run to kin's axes first (kin-convert --axes x,z,y "
              "for a shear in xz)");
}

void Box::require_shear_axes() const {
  const char* tilt = yz != 0.0 ? "yz" : xz != 0.0 && xy == 0.0 ? "xz" : nullptr;
  if (tilt == nullptr) return;
  throw Error(std::string("the box is tilted in ") + tilt + " (a shear in " + tilt +
              "?): kin's shear is flow x, gradient y; bring the run to kin's axes first "
              "(kin-convert --axes x,z,y for a shear in xz)");
}

bool operator==(const Box& a, const Box& b) {
  return a.lo == b.lo && a.lengths == b.lengths && a.xy == b.xy && a.xz == b.xz && a.yz == b.yz &&
         a.periodic == b.periodic && a.sheared == b.sheared && a.shear_rate == b.shear_rate;
}

}  // namespace kin
