// kin.Strain: kin-strain's local deformation over a lag or since a reference frame (F, D2min,
// strain; kin/strain.hpp), frames given in time order, each that has its reference getting the
// columns.
#include "kin/strain.hpp"

#include <cmath>
#include <memory>

#include "bindings.hpp"
#include "kin/error.hpp"

namespace kin::python {

namespace {

class PyStrain {
 public:
  PyStrain(std::int64_t lag, std::optional<std::int64_t> reference, const std::string& convention,
           std::optional<double> cutoff, std::optional<double> diameter, int min_neighbours, double min_eigen_ratio,
           std::optional<double> dt, const py::object& gdot)
      : reference_{lag, reference}, dt_(dt), gdot_(shear_rate_choice(gdot, false)) {
    const auto c = parse_strain_convention(convention);
    if (!c) throw UsageError("convention: ovito or lammps");
    if (lag < 1) throw UsageError("lag must be at least 1");
    if (reference && *reference < 0) throw UsageError("reference: a frame index from 0");
    if (min_neighbours < 0) throw UsageError("min_neighbours must not be negative");
    if (!(min_eigen_ratio >= 0.0 && min_eigen_ratio <= 1.0)) throw UsageError("min_eigen_ratio must be in [0, 1]");
    for (const auto& v : {cutoff, diameter, dt}) {
      if (v && !(*v > 0.0 && std::isfinite(*v))) throw UsageError("cutoff, diameter and dt must be positive numbers");
    }
    options_ = {.convention = *c,
                .cutoff = cutoff.value_or(0.0),
                .diameter = diameter.value_or(0.0),
                .min_neighbours = min_neighbours,
                .min_eigen_ratio = min_eigen_ratio};
  }

  bool add(PyFrame& f) {
    resolve_shear_rate(f.frame, gdot_);
    if (!strain_) {
      strain_.emplace(options_, reference_, GrainTracker::Options{dt_});
    }
    const auto counts = without_gil([&] { return strain_->add(f.frame); });
    if (!counts) return false;
    total_ += *counts;
    return true;
  }

  py::dict counts() const {
    py::dict d;
    d["grains"] = total_.grains;
    d["without_reference"] = total_.without_reference;
    d["too_few_neighbours"] = total_.too_few_neighbours;
    d["near_singular"] = total_.near_singular;
    d["lost_pairs"] = total_.lost_pairs;
    d["cutoff"] = total_.cutoff;  // (the last frame's: 2 d of each reference unless given)
    return d;
  }
  std::vector<std::string> notes() const { return strain_ ? strain_->notes() : std::vector<std::string>{}; }

 private:
  StrainOptions options_;
  StrainReference reference_;
  std::optional<double> dt_;
  ShearRateChoice gdot_;
  std::optional<AtomicStrain> strain_;
  StrainCounts total_;
};

}  // namespace

void bind_strain(py::module_& m) {
  py::class_<PyStrain>(
      m, "Strain", R"(Strain(lag=1, reference=None, convention="ovito", cutoff=None, diameter=None, min_neighbours=0,
min_eigen_ratio=1e-3, dt=None, gdot=None)

kin-strain: each grain's local deformation between a reference frame and this one, for frames
given in time order to add(frame): the deformation gradient F that maps the vectors to its
neighbours closer than the cutoff (default 2 d, d the mean diameter of each reference frame) best from then to now
(F = W V^-1), the nonaffine residual D2min = sum |d - F d0|^2 (Falk & Langer 1998), the strain E,
shear_strain and volumetric_strain, as columns D2min shear_strain volumetric_strain, Fxx Fxy Fyx
Fyy (3D: all nine), Exx Eyy Exy (3D: and Ezz Exz Eyz) and strain_neighbours. The reference is
`lag` frames before, or the fixed frame `reference` (an index from 0). Grains are followed by id
through periodic and Lees-Edwards images (gdot: the rate, "auto" (fitted), else the frames'). convention "ovito"
(OVITO's Atomic Strain) or "lammps" (fix nonaffine/displacement). NaN where OVITO and LAMMPS write
0: a grain not in the reference frame, with fewer than min_neighbours neighbours (0: the
dimension), or V near singular; counted in counts.)")
      .def(py::init<std::int64_t, std::optional<std::int64_t>, const std::string&, std::optional<double>,
                    std::optional<double>, int, double, std::optional<double>, const py::object&>(),
           py::arg("lag") = 1, py::arg("reference") = py::none(), py::arg("convention") = "ovito",
           py::arg("cutoff") = py::none(), py::arg("diameter") = py::none(),
           py::arg("min_neighbours") = StrainOptions{}.min_neighbours,
           py::arg("min_eigen_ratio") = StrainOptions{}.min_eigen_ratio, py::arg("dt") = py::none(),
           py::arg("gdot") = py::none())
      .def("add", &PyStrain::add, py::arg("frame"),
           "Follows the frame's grains and adds the strain columns; False for a frame before its reference "
           "(it gets none: kin-strain does not write it)")
      .def_property_readonly("counts", &PyStrain::counts, "The grains measured and those that got NaN, and why")
      .def_property_readonly("notes", &PyStrain::notes, "How the grains were followed");
}

}  // namespace kin::python
