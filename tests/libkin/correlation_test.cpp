#include "kin/correlation.hpp"

#include <fftw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "kin/error.hpp"

namespace kin {
namespace {

// A Gaussian random field that is periodic in the box's own coordinates (so across
// Lees-Edwards images too), with correlation exp(-r^2 / (4 s^2)) in the lab less its mean over
// the box: white noise on a fine grid over the box, its Fourier modes given unit amplitude and
// no mean, filtered by exp(-|k|^2 s^2 / 2) with k the lab wavevector of each mode of the
// (possibly tilted) box. Sampled at random grain positions.
struct Sample {
  Box box;
  std::vector<double> x, y, v;
};

Sample gaussian_field(double length, double tilt, double s, std::uint64_t seed) {
  Sample out;
  out.box.lengths = {length, length, 1.0};
  out.box.xy = tilt * length;
  const int n = static_cast<int>(length * 2);  // grid spacing 0.5
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> noise(static_cast<std::size_t>(n * n));
  for (double& w : noise) w = g(rng);
  std::vector<std::complex<double>> spec(static_cast<std::size_t>(n * (n / 2 + 1)));
  fftw_plan fwd = fftw_plan_dft_r2c_2d(n, n, noise.data(), reinterpret_cast<fftw_complex*>(spec.data()), FFTW_ESTIMATE);
  fftw_execute(fwd);
  fftw_destroy_plan(fwd);
  // Random phases, unit amplitudes: the realisation's power spectrum is the expected one
  // exactly, so its correlation is the known one and not only on average (a white-noise
  // periodogram scatters the correlation length by several percent from box to box).
  for (auto& z : spec) z = std::abs(z) > 0.0 ? z / std::abs(z) : 0.0;
  spec[0] = 0.0;
  const double lx = length, ly = length, xy = out.box.xy;
  for (int q = 0; q < n; ++q) {  // along b (rows)
    const int qq = q <= n / 2 ? q : q - n;
    for (int p = 0; p <= n / 2; ++p) {  // along a
      const double kx = 2.0 * std::numbers::pi * p / lx;
      const double ky = 2.0 * std::numbers::pi * (qq - p * xy / lx) / ly;
      spec[static_cast<std::size_t>(q * (n / 2 + 1) + p)] *= std::exp(-0.5 * (kx * kx + ky * ky) * s * s);
    }
  }
  std::vector<double> field(static_cast<std::size_t>(n * n));
  fftw_plan bwd = fftw_plan_dft_c2r_2d(n, n, reinterpret_cast<fftw_complex*>(spec.data()), field.data(), FFTW_ESTIMATE);
  fftw_execute(bwd);
  fftw_destroy_plan(bwd);
  double var = 0.0;
  for (const double f : field) var += f * f;
  const double scale = 1.0 / std::sqrt(var / static_cast<double>(field.size()));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int grains = static_cast<int>(length * length);
  for (int k = 0; k < grains; ++k) {
    const double s0 = u(rng), s1 = u(rng);
    const Vec3 r = out.box.from_fractional({s0, s1, 0.5});
    const int i = std::min(n - 1, static_cast<int>(s0 * n)), j = std::min(n - 1, static_cast<int>(s1 * n));
    out.x.push_back(r[0]);
    out.y.push_back(r[1]);
    out.v.push_back(scale * field[static_cast<std::size_t>(j * n + i)]);
  }
  return out;
}

std::vector<double> deltas(double max, double step) {
  std::vector<double> d;
  for (double x = 0.0; x <= max + 1e-9; x += step) d.push_back(x);
  return d;
}

// With the field's correlation exp(-r^2/(4 s^2)) and the coarse-graining kernel exp(-r^2/l^2)
// (normalised), C(D) = A exp(-D^2 / (2 S^2)), S^2 = 2 s^2 + l^2/2, A = 2 s^2 / S^2; its integral
// is A S sqrt(pi/2). The map's C (normalised at zero offset) is that of the smoothed field,
// exp(-D^2 / (2 S'^2)), S'^2 = 2 s^2 + l^2 (the kernel applied on both sides).
// The values are taken about each frame's mean, which takes the correlation's mean over the box
// off everywhere: its 2D integral over the area, 4 pi s^2 / L^2 for the field, the same after
// coarse-graining (the kernel is normalised). Over 0..D that is D times as much off a length.
// The along-y integral stops at 12 (beyond, C is below 1e-4 and only adds noise).
constexpr double kS = 2.0, kL = 1.0, kBox = 100.0, kMax = 12.0;
constexpr double kMeanShift = 4.0 * std::numbers::pi * kS * kS / (kBox * kBox);

// Both estimators on the same frames, in an orthogonal and a Lees-Edwards (tilted) box. With
// the realisations' spectrum exact, what scatters is the grains' random positions: over 8 frames
// of 10^4 grains the along-y length came within 1.5% of its expectation and the map's within
// 0.4% (three sets of seeds); each is held to 3%, the map to 2%.
TEST(Correlation, GaussianFieldGivesTheKnownLengths) {
  const double big_s2 = 2 * kS * kS + 0.5 * kL * kL;
  const double along_expected =
      2 * kS * kS / big_s2 * std::sqrt(big_s2) * std::sqrt(std::numbers::pi / 2) - kMeanShift * kMax;
  // The map is normalised by the smoothed field's own variance (kernel applied on both sides).
  const double big_s = std::sqrt(2 * kS * kS + kL * kL);
  const double field_variance = 2 * kS * kS / (2 * kS * kS + kL * kL);
  const double map_expected = big_s * std::sqrt(std::numbers::pi / 2) - kMeanShift / field_variance * kMax;
  for (const double tilt : {0.0, 0.3}) {
    // Steps of 2: trapezoids are all but exact for a Gaussian this wide.
    CorrelationAlongY corr(deltas(kMax, 2.0), kL);
    CorrelationMap map(0.5, kL);
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const Sample f = gaussian_field(kBox, tilt, kS, seed);
      corr.add(f.box, 2, f.x, f.y, {}, f.v);
      map.add(f.box, 2, f.x, f.y, {}, f.v);
    }
    const double along = integrate(corr.deltas(), corr.correlation()) / along_expected;
    const double map_x = map.length_x(kMax) / map_expected, map_y = map.length_y(kMax) / map_expected;
    EXPECT_NEAR(map.at(0, 0), 1.0, 1e-12);
    EXPECT_NEAR(along, 1.0, 0.03) << "tilt " << tilt;
    EXPECT_NEAR(map_y, 1.0, 0.02) << "tilt " << tilt;
    EXPECT_NEAR(map_x, 1.0, 0.02) << "tilt " << tilt;
  }
}

// The same field in 3D, periodic in the (possibly tilted) box's own coordinates: a mode
// (p, q, r) has the lab wavevector k with k.a = 2 pi p, k.b = 2 pi q, k.c = 2 pi r.
struct Sample3 {
  Box box;
  std::vector<double> x, y, z, v;
};

Sample3 gaussian_field_3d(double length, double tilt, double s, std::uint64_t seed) {
  Sample3 out;
  out.box.lengths = {length, length, length};
  out.box.xy = tilt * length;
  out.box.xz = 0.5 * tilt * length;
  out.box.yz = -0.25 * tilt * length;
  const int n = static_cast<int>(length * 2);  // grid spacing 0.5
  const auto n3 = static_cast<std::size_t>(n) * n * n;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> noise(n3);
  for (double& w : noise) w = g(rng);
  const int half = n / 2 + 1;
  std::vector<std::complex<double>> spec(static_cast<std::size_t>(n) * n * half);
  fftw_plan fwd =
      fftw_plan_dft_r2c_3d(n, n, n, noise.data(), reinterpret_cast<fftw_complex*>(spec.data()), FFTW_ESTIMATE);
  fftw_execute(fwd);
  fftw_destroy_plan(fwd);
  for (auto& c : spec) c = std::abs(c) > 0.0 ? c / std::abs(c) : 0.0;
  spec[0] = 0.0;
  const Box& b = out.box;
  for (int r = 0; r < n; ++r) {  // along c (slowest)
    const int rr = r <= n / 2 ? r : r - n;
    for (int q = 0; q < n; ++q) {  // along b
      const int qq = q <= n / 2 ? q : q - n;
      for (int p = 0; p < half; ++p) {  // along a
        const double kx = 2.0 * std::numbers::pi * p / b.length(0);
        const double ky = (2.0 * std::numbers::pi * qq - kx * b.xy) / b.length(1);
        const double kz = (2.0 * std::numbers::pi * rr - kx * b.xz - ky * b.yz) / b.length(2);
        spec[(static_cast<std::size_t>(r) * n + q) * half + p] *=
            std::exp(-0.5 * (kx * kx + ky * ky + kz * kz) * s * s);
      }
    }
  }
  std::vector<double> field(n3);
  fftw_plan bwd =
      fftw_plan_dft_c2r_3d(n, n, n, reinterpret_cast<fftw_complex*>(spec.data()), field.data(), FFTW_ESTIMATE);
  fftw_execute(bwd);
  fftw_destroy_plan(bwd);
  double var = 0.0;
  for (const double f : field) var += f * f;
  const double scale = 1.0 / std::sqrt(var / static_cast<double>(n3));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int grains = static_cast<int>(length * length * length);
  for (int k = 0; k < grains; ++k) {
    const double s0 = u(rng), s1 = u(rng), s2 = u(rng);
    const Vec3 pos = b.from_fractional({s0, s1, s2});
    const int i = std::min(n - 1, static_cast<int>(s0 * n)), j = std::min(n - 1, static_cast<int>(s1 * n));
    const int l = std::min(n - 1, static_cast<int>(s2 * n));
    out.x.push_back(pos[0]);
    out.y.push_back(pos[1]);
    out.z.push_back(pos[2]);
    out.v.push_back(scale * field[(static_cast<std::size_t>(l) * n + j) * n + i]);
  }
  return out;
}

// In 3D the coarse-grained correlation is C(D) = A exp(-D^2 / (2 S^2)) with the same S, and
// A = (2 s^2 / S^2)^(3/2); the mean taken off is the correlation's mean over the volume,
// (4 pi s^2)^(3/2) / V. The map's lengths along x, y and z are S' sqrt(pi/2) less that shift
// over the smoothed field's variance (2 s^2 / S'^2)^(3/2).
TEST(Correlation, GaussianFieldIn3DGivesTheKnownLengthsAlongEveryAxisAndInAnyTilt) {
  constexpr double s = 1.5, l = 1.0, box = 24.0, max = 9.0;
  const double shift = std::pow(4.0 * std::numbers::pi * s * s, 1.5) / (box * box * box);
  const double big_s2 = 2 * s * s + 0.5 * l * l;
  const double along_expected =
      std::pow(2 * s * s / big_s2, 1.5) * std::sqrt(big_s2) * std::sqrt(std::numbers::pi / 2) - shift * max;
  const double big_s = std::sqrt(2 * s * s + l * l);
  const double field_variance = std::pow(2 * s * s / (big_s * big_s), 1.5);
  const double map_expected = big_s * std::sqrt(std::numbers::pi / 2) - shift / field_variance * max;
  for (const double tilt : {0.0, 0.3}) {
    CorrelationAlongY corr(deltas(max, 1.5), l);
    CorrelationMap map(0.5, l);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Sample3 f = gaussian_field_3d(box, tilt, s, seed);
      corr.add(f.box, 3, f.x, f.y, f.z, f.v);
      map.add(f.box, 3, f.x, f.y, f.z, f.v);
    }
    EXPECT_EQ(map.dim(), 3);
    EXPECT_NEAR(map.at(0, 0, 0), 1.0, 1e-12);
    const double along = integrate(corr.deltas(), corr.correlation()) / along_expected;
    EXPECT_NEAR(along, 1.0, 0.03) << "tilt " << tilt;
    EXPECT_NEAR(map.length_x(max) / map_expected, 1.0, 0.03) << "tilt " << tilt;
    EXPECT_NEAR(map.length_y(max) / map_expected, 1.0, 0.03) << "tilt " << tilt;
    EXPECT_NEAR(map.length_z(max) / map_expected, 1.0, 0.03) << "tilt " << tilt;
  }
}

// C(D) summed the slow way: every grain's field at every separation over every image of
// every grain within reach (images up to one box away along a and c, two along b).
std::vector<double> brute_force_correlation(const Box& box, int dim, const Sample3& f, const std::vector<double>& d,
                                            double l) {
  const double reach2 = 9.0 * l * l;
  double mean = 0.0;
  for (const double v : f.v) mean += v;
  mean /= static_cast<double>(f.v.size());
  std::vector<Vec3> r;
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    Vec3 p{f.x[i], f.y[i], dim == 3 ? f.z[i] : 0.0};
    box.wrap(p);
    r.push_back(p);
  }
  std::vector<double> numerator(d.size(), 0.0);
  double denominator = 0.0;
  const int c_images = dim == 3 ? 1 : 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double vi = f.v[i] - mean;
    denominator += vi * vi;
    for (std::size_t k = 0; k < d.size(); ++k) {
      const Vec3 p{r[i][0], r[i][1] + d[k], r[i][2]};
      double sw = 0.0, swv = 0.0;
      for (std::size_t j = 0; j < r.size(); ++j) {
        for (int na = -1; na <= 1; ++na) {
          for (int nb = -2; nb <= 2; ++nb) {
            for (int nc = -c_images; nc <= c_images; ++nc) {
              const Vec3 shift = box.image_shift(na, nb, nc);
              const double dx = r[j][0] + shift[0] - p[0], dy = r[j][1] + shift[1] - p[1];
              const double dz = dim == 3 ? r[j][2] + shift[2] - p[2] : 0.0;
              const double d2 = dx * dx + dy * dy + dz * dz;
              if (d2 < reach2) {
                const double w = std::exp(-d2 / (l * l));
                sw += w;
                swv += w * (f.v[j] - mean);
              }
            }
          }
        }
      }
      if (sw > 0.0) numerator[k] += vi * swv / sw;
    }
  }
  for (double& c : numerator) c /= denominator;
  return numerator;
}

Sample3 random_grains(const Box& box, int dim, int count, std::uint64_t seed) {
  Sample3 f;
  f.box = box;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < count; ++k) {
    const Vec3 p = box.from_fractional({u(rng), u(rng), dim == 3 ? u(rng) : 0.0});
    f.x.push_back(p[0]);
    f.y.push_back(p[1]);
    f.z.push_back(p[2]);
    f.v.push_back(g(rng) + 0.3 * std::sin(p[1]));  // some structure along y
  }
  return f;
}

// Both ways of gathering (all separations of a grain at once from columns along y, for
// ascending separations in a box tilted at most in xy and xz; each separation on its own
// otherwise, here separations given in descending order and a tilt yz) give the sums of every
// image within reach, to rounding: in 2D and 3D, through Lees-Edwards images, with separations
// past the box height, in equal steps and not, in a sparse frame. (The width is not a divisor of the steps: a
// grain's own image at D = reach would be a tie that rounding breaks either way.)
TEST(Correlation, EveryWayOfGatheringGivesTheSumOverEveryImageWithinReach) {
  struct Case {
    const char* name;
    int dim;
    Vec3 lengths;
    double xy, xz, yz;
    int grains;
  };
  const Case cases[] = {
      {"2D sheared", 2, {16.0, 11.0, 1.0}, 3.7, 0.0, 0.0, 200},
      {"3D xy and xz", 3, {8.5, 7.5, 8.0}, -2.1, 1.3, 0.0, 250},
      {"3D yz", 3, {8.0, 8.0, 8.0}, 1.0, 0.0, 0.7, 250},
      {"3D sparse (fewer columns than the width allows)", 3, {40.0, 30.0, 40.0}, 5.0, 0.0, 0.0, 40},
  };
  constexpr double kWidth = 0.9;
  const std::vector<double> equal = deltas(9.0, 0.5);
  std::vector<double> unequal;
  for (double x = 0.0; x <= 9.0; x += 0.2 + 0.1 * x) unequal.push_back(x);
  for (const Case& c : cases) {
    Box box;
    box.lengths = c.lengths;
    box.xy = c.xy, box.xz = c.xz, box.yz = c.yz;
    box.set_shear(0.1);
    const Sample3 f = random_grains(box, c.dim, c.grains, 5);
    const std::vector<double>* lists[] = {&equal, &unequal};
    for (const std::vector<double>* list : lists) {
      const std::vector<double> descending(list->rbegin(), list->rend());
      const auto ascending_expected = brute_force_correlation(box, c.dim, f, *list, kWidth);
      for (const std::vector<double>* order : {list, &descending}) {
        const std::vector<double>& d = *order;
        CorrelationAlongY corr(d, kWidth);
        corr.add(box, c.dim, f.x, f.y, c.dim == 3 ? std::span<const double>(f.z) : std::span<const double>(), f.v);
        const std::vector<double> expected =
            order == list ? ascending_expected
                          : std::vector<double>(ascending_expected.rbegin(), ascending_expected.rend());
        const auto got = corr.correlation();
        for (std::size_t k = 0; k < d.size(); ++k) {
          EXPECT_NEAR(got[k], expected[k], 1e-12 * std::max(1.0, std::abs(expected[k])))
              << c.name << ", D = " << d[k] << (d.front() > d.back() ? " (descending)" : "");
        }
      }
    }
  }
}

// A box that is not periodic along an axis has no images there to sum over: refused (before,
// the cells were wrapped as if it were, and grains on opposite faces counted as neighbours).
TEST(Correlation, ABoxNotPeriodicAlongAnAxisIsRefused) {
  Box box;
  box.lengths = {20.0, 20.0, 1.0};
  box.periodic = {false, true, true};
  const std::vector<double> x{0.5, 19.5, 10.0}, y{10.0, 10.0, 5.0}, v{1.0, -1.0, 0.5};
  auto expect_refused = [](auto&& add) {
    try {
      add();
      ADD_FAILURE() << "no error for a box not periodic along x";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("not along x"), std::string::npos) << e.what();
    }
  };
  CorrelationAlongY corr(deltas(4.0, 1.0), 1.0);
  expect_refused([&] { corr.add(box, 2, x, y, {}, v); });
  CorrelationMap map(1.0, 1.0);
  expect_refused([&] { map.add(box, 2, x, y, {}, v); });
}

TEST(Correlation, WhiteNoiseIsUncorrelatedBeyondAFewWidths) {
  Sample f;
  f.box.lengths = {60.0, 60.0, 1.0};
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 60.0);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 3600; ++k) {
    f.x.push_back(u(rng));
    f.y.push_back(u(rng));
    f.v.push_back(g(rng));
  }
  CorrelationAlongY corr(deltas(20.0, 0.5), kL);
  corr.add(f.box, 2, f.x, f.y, {}, f.v);
  const auto c = corr.correlation();
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (corr.deltas()[k] >= 3.0 * kL) {
      EXPECT_NEAR(c[k], 0.0, 0.05) << "D=" << corr.deltas()[k];
    }
  }
  EXPECT_GT(c[0], 0.15);  // the grain itself weighs in at D = 0
}

}  // namespace
}  // namespace kin
