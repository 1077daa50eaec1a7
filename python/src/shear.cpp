// kin.shear: kin-shear's simulation (kin::sim::PlaneShearRun), its frames yielded one at a time:
// the same frames as the tool for the same parameters, bit for bit, whatever the threads.
#include <omp.h>

#include "bindings.hpp"
#include "kin/error.hpp"
#include "kin/sim/plane_shear.hpp"

namespace kin::python {

namespace {

class ShearRun {
 public:
  explicit ShearRun(const sim::PlaneShearParameters& p) : run_(p) {}

  PyFrame next() {
    PyFrame f;
    const bool got = without_gil([&] {
      while (!run_.done()) {
        if (run_.advance()) {
          run_.fill(f.frame);
          return true;
        }
      }
      return false;
    });
    if (!got) throw py::stop_iteration();
    return f;
  }
  const sim::PlaneShearRun& run() const { return run_; }

 private:
  sim::PlaneShearRun run_;
};

}  // namespace

void bind_shear(py::module_& m) {
  const sim::PlaneShearParameters d;
  py::class_<ShearRun>(m, "ShearRun", "The frames of kin.shear, one at a time (an iterator).")
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", &ShearRun::next)
      .def("__len__", [](const ShearRun& r) { return r.run().frames_total(); })
      .def_property_readonly("time_step", [](const ShearRun& r) { return r.run().simulation().time_step(); })
      .def_property_readonly("steps_per_frame", [](const ShearRun& r) { return r.run().steps_per_interval(); })
      .def_property_readonly("frames_done", [](const ShearRun& r) { return r.run().frames_done(); });

  m.def(
      "shear",
      [](double inertial, std::int64_t grains, double length, double preshear, double strain, double every,
         std::uint64_t seed, double friction, const std::string& friction_cap, double restitution, double stiffness,
         double steps_per_contact) {
        sim::PlaneShearParameters p;
        p.inertial = inertial, p.grains = grains, p.length = length, p.preshear = preshear, p.strain = strain;
        p.every = every, p.seed = seed;
        p.law.friction = friction, p.law.restitution = restitution, p.law.normal_stiffness = stiffness;
        if (friction_cap != "compressive" && friction_cap != "magnitude") {
          throw UsageError("friction_cap: compressive or magnitude");
        }
        p.law.friction_cap = friction_cap == "magnitude" ? sim::FrictionCap::magnitude : sim::FrictionCap::compressive;
        if (!(steps_per_contact >= 5.0 && steps_per_contact <= 1e6)) throw UsageError("steps_per_contact: 5 to 10^6");
        // (As kin-shear: the fraction only when it is asked for, so the default's bits are the tool's.)
        if (steps_per_contact != 1.0 / sim::PlaneShearParameters{}.time_step_fraction) {
          p.time_step_fraction = 1.0 / steps_per_contact;
        }
        try {
          p.check();
        } catch (const UsageError&) {
          throw;
        } catch (const Error& e) {
          throw UsageError(e.what());
        }
        return without_gil([&] { return ShearRun(p); });
      },
      py::kw_only(), py::arg("inertial") = d.inertial, py::arg("grains") = d.grains, py::arg("length") = d.length,
      py::arg("preshear") = d.preshear, py::arg("strain") = d.strain, py::arg("every") = d.every,
      py::arg("seed") = d.seed, py::arg("friction") = d.law.friction, py::arg("friction_cap") = "compressive",
      py::arg("restitution") = d.law.restitution, py::arg("stiffness") = d.law.normal_stiffness,
      py::arg("steps_per_contact") = 1.0 / d.time_step_fraction,
      R"(shear(*, inertial, grains, length, preshear, strain, every, seed, friction, friction_cap, restitution,
stiffness, steps_per_contact) -> iterator of Frames: kin-shear's plane-shear DEM (section II of
Shekari et al. 2023): 2D disks with diameters uniform in d(1 +- 0.2), linear spring-dashpot contacts
(k_n = stiffness P), Cundall-Strack friction, Lees-Edwards boundaries at gdot = I/t_i and constant
pressure P, from a loose random packing; preshear, then one frame every `every` strain. Units:
d = rho = P = 1 (t_i = 1). The frames are the tool's for the same options, bit for bit; threads from
OMP_NUM_THREADS (the results do not depend on them). kin.write("run.xyz", kin.shear(...)) writes
the run as kin-shear -o run.xyz does.)");
}

}  // namespace kin::python
