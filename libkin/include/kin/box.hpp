#pragma once
// Box: an orthogonal or triclinic periodic cell, in LAMMPS's convention, and the one place
// where periodic and Lees-Edwards images are computed.
//
// Edge vectors: a = (Lx, 0, 0), b = (xy, Ly, 0), c = (xz, yz, Lz), origin lo. The box holds
// lo and the edge lengths, not lo and hi: lengths are what physics and most formats use, and
// lo + L does not give back every hi in floating point (hi() is derived).
//
// A box is either a static cell (a crystal's tilt is only geometry) or sheared: a Lees-Edwards
// box, whose tilt xy is the current image offset and whose shear rate is known. kin's shear is
// flow x, gradient y. One sign convention everywhere: the image of a point across n_b box
// vectors b (the upper y face for n_b = 1) is displaced by n_b b (so by n_b xy in x) and, for
// velocities, moves at n_b * shear_rate * Ly in vx relative to the original. Only the offset
// modulo Lx is physical (LAMMPS flips the tilt by Lx when it passes Lx/2).
#include <array>
#include <cmath>

namespace kin {

using Vec3 = std::array<double, 3>;

struct Box {
  Vec3 lo{0.0, 0.0, 0.0};
  Vec3 lengths{1.0, 1.0, 1.0};  // Lx, Ly, Lz
  double xy = 0.0;              // tilt of b along x
  double xz = 0.0;              // tilt of c along x (3D only)
  double yz = 0.0;              // tilt of c along y (3D only)
  std::array<bool, 3> periodic{true, true, true};
  // Lees-Edwards: whether the box is sheared, and at what rate d(vx)/dy of the images. A tilted
  // box that is not sheared is a static triclinic cell.
  bool sheared = false;
  double shear_rate = 0.0;

  double length(int axis) const { return lengths[axis]; }
  double hi(int axis) const { return lo[axis] + lengths[axis]; }
  Vec3 hi() const { return {hi(0), hi(1), hi(2)}; }
  bool triclinic() const { return xy != 0.0 || xz != 0.0 || yz != 0.0; }
  bool lees_edwards() const { return sheared; }
  // Sets the Lees-Edwards shear rate (the box becomes sheared). Throws kin::Error for a rate
  // that is not finite: every image velocity, dvx and gradient would be NaN.
  void set_shear(double rate);
  // vx of the image across the upper y face relative to the original.
  double shear_velocity() const { return shear_rate * length(1); }
  Vec3 centre() const;

  // Images, inline: hot loops call them once per pair. The displacement of the image
  // na a + nb b + nc c of a point, and the vx it moves at relative to the point.
  Vec3 image_shift(int na, int nb, int nc) const {
    return {na * lengths[0] + nb * xy + nc * xz, nb * lengths[1] + nc * yz, nc * lengths[2]};
  }
  double image_shift_x(int na, int nb) const { return na * lengths[0] + nb * xy; }  // 2D, along x
  double image_shift_y(int nb) const { return nb * lengths[1]; }                    // 2D, along y
  double image_vx(int nb) const { return nb * shear_velocity(); }

  // Edge vectors as rows: a, b, c.
  std::array<Vec3, 3> edges() const;
  // The distance between opposite faces along each edge direction (the volume over the face
  // the other edges span; 2D: the area over the other edge's length, and 1 along z): what fits
  // in the box across each edge, however tilted.
  Vec3 face_distances(int dim) const;
  // Reduced (fractional) coordinates of a point: r = lo + s0 a + s1 b + s2 c.
  Vec3 to_fractional(const Vec3& r) const;
  Vec3 from_fractional(const Vec3& s) const;

  // The shortest image of a displacement d = rj - ri along the periodic axes, reduced z
  // first, then y, then x (exact for |tilt| <= half the edge it tilts along, as LAMMPS's
  // domain keeps it): dr = d + na a + nb b + nc c, and j's image there moves at
  // vj + image_vx(image_b) in vx.
  struct Image {
    Vec3 dr;
    int image_b;  // nb above
    double dvx;   // image_vx(image_b): what to add to vj - vi (Lees-Edwards)
  };
  Image minimum_image(const Vec3& d) const;

  // Maps a point back into the primary cell along the periodic axes; image counts (how many
  // edges were subtracted along a, b, c) are returned so velocities can follow.
  std::array<int, 3> wrap(Vec3& r) const;
  // Wraps a point and shifts its vx by the Lees-Edwards image velocity when it crosses y.
  void wrap(Vec3& r, double& vx) const;
  // Maps a point to its image in the lab cuboid [lo, lo + L) (along the periodic axes): a
  // unit cell of the lattice too, whatever the tilt, for pictures on a lab grid.
  void wrap_to_cuboid(Vec3& r) const;

  // The analyses of shear (kin's: flow x, gradient y) need a sheared box to shear in xy: throws
  // kin::Error naming the tilt when a sheared box is tilted in yz (its images across z would be
  // displaced along the gradient) or in xz alone (a shear in xz). A static tilt xz beside the
  // shear's xy is fine: images across z are displaced along the flow and move with it.
  void require_xy_shear() const;
  // The same for analyses along kin's shear axes that need no shear rate (C along y, the
  // correlation map): a box tilted in yz, or in xz alone, is refused even when no shear rate is
  // known — a LAMMPS dump of a shear in xz carries none, and is such a box.
  void require_shear_axes() const;
};

bool operator==(const Box& a, const Box& b);

}  // namespace kin
