// The per-frame analyses, with the tools' names and defaults: kin.nonaffine, kin.gradient and
// kin.pairs (kin-nonaffine, kin-gradient, kin-pairs), kin.grid (kin-grid), and the functions of
// numbers: kin.blocks (block errors), kin.autocorrelation_time and kin.fit_power_law (kin-fit).
// What a tool says on stderr of the values it resolved is put in frame.resolved instead.
#include <cmath>

#include "bindings.hpp"
#include "kin/affine.hpp"
#include "kin/block_average.hpp"
#include "kin/error.hpp"
#include "kin/grid_average.hpp"
#include "kin/number_format.hpp"
#include "kin/pairs.hpp"
#include "kin/power_law.hpp"
#include "kin/velocity_gradient.hpp"

namespace kin::python {

namespace {

double resolve_rate(PyFrame& f, const py::object& gdot, bool required, ShearRateUse use) {
  auto choice = shear_rate_choice(gdot, required);
  choice.use = use;
  const Resolved rate = without_gil([&] { return resolve_shear_rate(f.frame, choice); });
  f.resolved["shear_rate"] = rate;
  return rate.value;
}

double resolve_neighbour_cutoff(PyFrame& f, std::optional<double> cutoff, std::optional<double> diameter) {
  for (const auto& v : {cutoff, diameter}) {
    if (v && !(*v > 0.0 && std::isfinite(*v))) throw UsageError("cutoff and diameter must be positive numbers");
  }
  const Resolved c = resolve_cutoff(f.frame, cutoff, diameter);
  f.resolved["cutoff"] = c;
  if (!cutoff) f.resolved["diameter"] = resolve_diameter(f.frame, diameter);
  return c.value;
}

// The calling thread's gradient, which keeps its buffers from frame to frame as a tool's do (one
// per Python thread: calls release the GIL and may run at once).
VelocityGradient& gradient_for(int min_neighbours, double min_eigen_ratio) {
  thread_local std::optional<VelocityGradient> gradient;
  thread_local VelocityGradientOptions options;
  if (!gradient || options.min_neighbours != min_neighbours || options.min_eigen_ratio != min_eigen_ratio) {
    options = {.cutoff = 0.0, .min_neighbours = min_neighbours, .min_eigen_ratio = min_eigen_ratio};
    gradient.emplace(options);
  }
  return *gradient;
}

std::vector<double> numbers(const py::handle& values) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!a || a.ndim() != 1) throw UsageError("give a one-dimensional array of numbers");
  return {a.data(), a.data() + a.size()};
}

py::dict fit_dict(const PowerLawFit& fit) {
  py::dict d;
  d["prefactor"] = fit.prefactor;
  d["exponent"] = fit.exponent;
  d["prefactor_error"] = fit.prefactor_error;
  d["exponent_error"] = fit.exponent_error;
  d["r_squared"] = fit.r_squared;
  d["points"] = fit.points;
  d["chi_squared"] = fit.chi_squared;
  d["error_scale"] = fit.error_scale;
  return d;
}

}  // namespace

ShearRateChoice shear_rate_choice(const py::object& gdot, bool required) {
  ShearRateChoice choice{.given = std::nullopt, .fit = false, .required = required};
  if (gdot.is_none()) return choice;
  if (py::isinstance<py::str>(gdot)) {
    if (gdot.cast<std::string>() != "auto") {
      throw UsageError("gdot: '" + gdot.cast<std::string>() + "' is neither a finite number nor 'auto'");
    }
    choice.fit = true;
    return choice;
  }
  const double v = gdot.cast<double>();
  if (!std::isfinite(v)) throw UsageError("gdot: " + format_number(v) + " is not a finite number");
  choice.given = v;
  return choice;
}

void bind_analyses(py::module_& m) {
  m.def(
      "nonaffine",
      [](py::object self, const py::object& gdot) {
        auto& f = self.cast<PyFrame&>();
        const double rate = resolve_rate(f, gdot, true, ShearRateUse::Flow);
        without_gil([&] { add_nonaffine_velocities(f.frame, rate); });
        return self;
      },
      py::arg("frame"), py::arg("gdot") = py::none(),
      R"(nonaffine(frame, gdot=None) -> frame: adds the velocity fluctuations about the affine shear flow,
dvx = vx - (u0 + gdot (y - y_c)), dvy = vy - <vy> (3D: dvz = vz - <vz>), y_c the box centre,
u0 = <vx - gdot (y - y_c)> (kin-nonaffine). gdot: a number (1/time), "auto" (a least-squares fit of
vx against y), or None: the frame's Lees-Edwards shear rate (an error when it has none). Velocities
in the frame's units. NaN: a grain whose component is NaN takes no part in its mean and gets NaN.
frame.resolved["shear_rate"] says which rate was used and where it came from.)");

  m.def(
      "gradient",
      [](py::object self, const py::object& gdot, std::optional<double> cutoff, std::optional<double> diameter,
         int min_neighbours, double min_eigen_ratio) {
        auto& f = self.cast<PyFrame&>();
        if (min_neighbours < 2) throw UsageError("min_neighbours must be at least 2");
        if (!(min_eigen_ratio >= 0.0 && min_eigen_ratio <= 1.0)) throw UsageError("min_eigen_ratio must be in [0, 1]");
        resolve_rate(f, gdot, false, ShearRateUse::Images);
        const double cut = resolve_neighbour_cutoff(f, cutoff, diameter);
        VelocityGradient& gradient = gradient_for(min_neighbours, min_eigen_ratio);
        const auto counts = without_gil([&] { return gradient.apply(f.frame, cut); });
        f.resolved["nan_too_few_neighbours"] = {static_cast<double>(counts.too_few_neighbours), "counted"};
        f.resolved["nan_near_singular"] = {static_cast<double>(counts.near_singular), "counted"};
        f.resolved["nan_velocities"] = {static_cast<double>(counts.nan_velocities), "counted"};
        return self;
      },
      py::arg("frame"), py::arg("gdot") = py::none(), py::kw_only(), py::arg("cutoff") = py::none(),
      py::arg("diameter") = py::none(), py::arg("min_neighbours") = VelocityGradientOptions{}.min_neighbours,
      py::arg("min_eigen_ratio") = VelocityGradientOptions{}.min_eigen_ratio,
      R"(gradient(frame, gdot=None, *, cutoff=None, diameter=None, min_neighbours=3, min_eigen_ratio=1e-3) -> frame:
adds each grain's velocity gradient L(a,b) = dv_a/dx_b by least squares over its neighbours closer
than the cutoff (eq. 4 of Shekari et al. 2023; kin-gradient): Lxx Lxy Lyx Lyy (3D: all nine, and the
symmetric D.. and antisymmetric W.. parts), eps_s = (Lxy+Lyx)/2, w = (Lxy-Lyx)/2, eps_v = trace, in
1/time, and neighbours. Relative velocities include the Lees-Edwards image velocity (gdot as in
nonaffine, None: the frame's rate or 0). cutoff: default 2 d, d the diameter given, else twice the
mean radius, else the mean_diameter metadata. NaN: a grain with fewer than min_neighbours neighbours,
or whose sum of r r^T has its smallest eigenvalue below min_eigen_ratio times the largest, or with a
NaN velocity among its neighbours' (counted in frame.resolved).)");

  m.def(
      "pairs",
      [](PyFrame& f, const py::object& gdot, std::optional<double> cutoff, std::optional<double> diameter) {
        resolve_rate(f, gdot, false, ShearRateUse::Images);
        const double cut = resolve_neighbour_cutoff(f, cutoff, diameter);
        PyFrame pairs;
        pairs.frame = without_gil([&] { return pair_frame(f.frame, cut, diameter); });
        pairs.frame.step = f.frame.step;
        pairs.frame.time = f.frame.time;
        pairs.resolved = f.resolved;
        pairs.identity = f.identity, pairs.index = f.index, pairs.inputs = f.inputs, pairs.where = f.where;
        return pairs;
      },
      py::arg("frame"), py::arg("gdot") = py::none(), py::kw_only(), py::arg("cutoff") = py::none(),
      py::arg("diameter") = py::none(),
      R"(pairs(frame, gdot=None, *, cutoff=None, diameter=None) -> Frame of pairs: every pair of neighbours closer
than the cutoff (default 2 d), once, i < j in index order, one a row: i, j (ids when the frame has
them, else indices), the separation r^ij = r_j - r_i (rx ry [rz] r) and the relative velocity
v^ij = v_j - v_i (dvx dvy [dvz]) with the Lees-Edwards image velocity of j (kin-pairs). Any statistic
takes it as it takes a frame of grains: kin.Pdf(["dvy"]).add(kin.pairs(frame)).)");

  m.def(
      "grid",
      [](const PyFrame& f, const std::string& column, double cell,
         std::optional<std::tuple<std::string, double, double>> slab, std::optional<double> diameter) {
        if (!(cell > 0.0 && std::isfinite(cell))) throw UsageError("cell must be a positive number");
        const double d = resolve_diameter(f.frame, diameter).value;
        std::optional<Slab> s;
        if (slab) {
          const auto& [axis, lo, hi] = *slab;
          if (axis.size() != 1 || std::string_view("xyz").find(axis[0]) == std::string_view::npos || !(lo < hi)) {
            throw UsageError("slab: give (axis, lo, hi) with axis 'x', 'y' or 'z' and lo < hi, in d");
          }
          s = Slab{static_cast<int>(std::string_view("xyz").find(axis[0])), lo * d, hi * d};
        }
        const GridAverage g = without_gil([&] { return grid_average(f.frame, column, cell * d, s); });
        std::vector<py::ssize_t> shape;
        for (int a = g.dim - 1; a >= 0; --a) shape.push_back(g.n[a]);
        py::array_t<double> mean(shape);
        py::array_t<std::int64_t> count(shape);
        auto* mp = mean.mutable_data();
        auto* cp = count.mutable_data();
        for (std::size_t k = 0; k < g.count.size(); ++k) {
          cp[k] = g.count[k];
          mp[k] =
              g.count[k] > 0 ? g.sum[k] / static_cast<double>(g.count[k]) : std::numeric_limits<double>::quiet_NaN();
        }
        py::dict out;
        for (int a = 0; a < g.dim; ++a) {
          py::array_t<double> centres(g.n[a]);
          for (int i = 0; i < g.n[a]; ++i) {
            const int idx[3] = {a == 0 ? i : 0, a == 1 ? i : 0, a == 2 ? i : 0};
            centres.mutable_at(i) = g.centre(idx[0], idx[1], idx[2])[g.axes[a]] / d;
          }
          out[py::str(std::string(1, "xyz"[g.axes[a]]))] = centres;
        }
        out["mean"] = mean;
        out["count"] = count;
        out["diameter"] = d;
        return out;
      },
      py::arg("frame"), py::arg("column"), py::kw_only(), py::arg("cell") = 1.0, py::arg("slab") = py::none(),
      py::arg("diameter") = py::none(),
      R"(grid(frame, column, *, cell=1.0, slab=None, diameter=None) -> dict: the column averaged over the cells of
a regular lab grid of cells about `cell` d across over the box's cuboid, grains taken through their
periodic and Lees-Edwards images into it (kin-grid). 2D frames give a 2D grid; 3D frames the 3D one,
or with slab=("z", a, b) (in d) the 2D grid of the grains with a <= z < b. Returns the cell centres
along each grid axis by its name ("x", "y", ..., in d), "mean" and "count" of shape (ny, nx) (3D:
(nz, ny, nx)), and "diameter". NaN values take no part; an empty cell's mean is NaN.)");

  m.def(
      "blocks",
      [](const py::handle& series, std::size_t blocks) {
        const auto values = numbers(series);
        const auto means = block_means(values, blocks);
        const auto e = block_estimate(means);
        py::dict d;
        d["mean"] = e.mean;
        d["error"] = e.error;
        d["blocks"] = e.blocks;
        d["block_means"] = py::array_t<double>(means.size(), means.data());
        d["autocorrelation_time"] = autocorrelation_time(values);
        return d;
      },
      py::arg("series"), py::arg("blocks"),
      R"(blocks(series, blocks) -> dict: the mean of a per-frame series and its standard error from `blocks` runs of
consecutive values (Flyvbjerg & Petersen 1989: sd of the block means / sqrt(blocks), sd with B-1;
block k holds values [n k/B, n (k+1)/B), as shard_by="block" splits frames), with the block means and
the integrated autocorrelation time in samples (Sokal's window), against which to check the block
length. NaN values take no part; fewer than two blocks give a NaN error. kin-blocks does this over
tables.)");

  m.def(
      "autocorrelation_time", [](const py::handle& series) { return autocorrelation_time(numbers(series)); },
      py::arg("series"),
      "The integrated autocorrelation time tau = 1/2 + sum rho(t) of a series, in samples (Sokal's window): 0.5 "
      "for uncorrelated values. NaN for fewer than 2 values or no spread.");

  m.def(
      "fit_power_law",
      [](const py::handle& x, const py::handle& y, const py::object& y_error) {
        const auto xs = numbers(x), ys = numbers(y);
        if (y_error.is_none()) return fit_dict(fit_power_law(xs, ys));
        const auto es = numbers(y_error);
        return fit_dict(fit_power_law(xs, ys, es));
      },
      py::arg("x"), py::arg("y"), py::arg("y_error") = py::none(),
      R"(fit_power_law(x, y, y_error=None) -> dict: y = a x^n by least squares on log y against log x (kin-fit),
with the standard errors of a and n and R^2 in log space; weighted by the points' errors when
y_error is given (w = (y/e)^2, errors scaled by sqrt(chi^2/(N-2)) when that is over 1; chi_squared
and error_scale are NaN unweighted). At least 3 points, x and y positive.)");
}

}  // namespace kin::python
