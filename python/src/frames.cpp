// kin.Box and kin.Frame. A frame's real and integer columns come to Python as numpy arrays that
// are views of the frame's own memory (no copy; the array keeps the frame alive), text columns
// as lists; frames are also made from numpy arrays, so that a simulation's output held in
// Python enters kin without a file.
#include <pybind11/operators.h>

#include <cmath>
#include <limits>

#include "bindings.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::python {

namespace {

py::array_t<double> vec3(const Vec3& v) { return py::array_t<double>(3, v.data()); }

// 2 or 3 numbers; a 2D box's third is `third` (its lengths' 1, its lo's 0).
Vec3 to_vec3(const std::vector<double>& v, const char* what, double third) {
  if (v.size() != 2 && v.size() != 3) throw UsageError(std::string(what) + " takes 2 or 3 numbers");
  return {v[0], v[1], v.size() == 3 ? v[2] : third};
}

// A view of a column's memory, owned by `owner` (the Python frame or table holding it).
template <class T>
py::array view(std::span<T> values, py::handle owner) {
  if (values.empty()) return py::array_t<std::remove_const_t<T>>(0);
  return py::array_t<std::remove_const_t<T>>({values.size()}, {sizeof(T)}, values.data(), owner);
}

py::object column_values(PyFrame& f, const std::string& name, py::handle owner) {
  const Column& column = f.frame.column(name);
  switch (column.type()) {
    case ColumnType::Real: return view(f.frame.real(name), owner);
    case ColumnType::Integer: return view(f.frame.integer(name), owner);
    case ColumnType::Text: break;
  }
  const auto text = f.frame.text(name);
  return py::cast(std::vector<std::string>(text.begin(), text.end()));
}

// Puts values into the column `name` (made when missing, of the type the values have: text
// for a list of strings, integer for integer or boolean arrays, real otherwise).
void set_column(PyFrame& f, const std::string& name, py::handle values) {
  Frame& frame = f.frame;
  if (py::isinstance<py::list>(values) && py::len(values) > 0 && py::isinstance<py::str>(values[py::int_(0)])) {
    const auto text = values.cast<std::vector<std::string>>();
    if (text.size() != frame.size()) {
      throw UsageError("column '" + name + "' has " + std::to_string(text.size()) + " values, the frame " +
                       std::to_string(frame.size()) + " grains");
    }
    auto& column = frame.add(name, ColumnType::Text);
    std::get<std::vector<std::string>>(column.data) = text;
    return;
  }
  const py::array array = py::array::ensure(values);
  if (!array) throw UsageError("column '" + name + "': give a numpy array or a list of strings");
  if (array.ndim() != 1 || static_cast<std::size_t>(array.size()) != frame.size()) {
    throw UsageError("column '" + name + "' has shape " + std::string(py::str(array.attr("shape"))) + ", the frame " +
                     std::to_string(frame.size()) + " grains");
  }
  const char kind = array.dtype().kind();
  const bool integer = kind == 'i' || kind == 'u' || kind == 'b';
  const bool existing_real = frame.has(name) && frame.column(name).type() == ColumnType::Real;
  if (integer && !existing_real) {
    const auto v = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(array);
    auto out = frame.add_integer(name);
    std::copy(v.data(), v.data() + v.size(), out.begin());
  } else {
    const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
    auto out = frame.add_real(name);
    std::copy(v.data(), v.data() + v.size(), out.begin());
  }
}

// An (N, 2) or (N, 3) array of numbers, N the grains (any N when n is not given).
py::array_t<double> rows(py::handle values, std::optional<std::size_t> n, const char* what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!a || a.ndim() != 2 || (n && static_cast<std::size_t>(a.shape(0)) != *n) || a.shape(1) < 2 || a.shape(1) > 3) {
    throw UsageError(std::string(what) + ": give an array of shape (N, 2) or (N, 3), N the grains");
  }
  return a;
}

py::object metadata_value(const std::string& text) {
  if (const auto i = parse_int(text)) return py::int_(*i);
  if (const auto d = parse_double(text)) return py::float_(*d);
  return py::str(text);
}

void set_metadata(Frame& frame, const py::dict& values) {
  frame.meta.clear();
  for (const auto& [key, value] : values) {
    const auto k = py::str(key).cast<std::string>();
    if (py::isinstance<py::bool_>(value)) {
      frame.meta.set(k, value.cast<bool>() ? "true" : "false");
    } else if (py::isinstance<py::int_>(value)) {
      frame.meta.set(k, std::to_string(value.cast<std::int64_t>()));
    } else if (py::isinstance<py::float_>(value)) {
      frame.meta.set(k, value.cast<double>());
    } else {
      frame.meta.set(k, py::str(value).cast<std::string>());
    }
  }
}

Box make_box(const std::vector<double>& lengths, std::optional<std::vector<double>> lo, double xy, double xz, double yz,
             std::optional<std::vector<bool>> periodic, std::optional<double> shear_rate) {
  Box box;
  box.lengths = to_vec3(lengths, "lengths", 1.0);
  if (lo) box.lo = to_vec3(*lo, "lo", 0.0);
  box.xy = xy, box.xz = xz, box.yz = yz;
  if (periodic) {
    if (periodic->size() != 2 && periodic->size() != 3) throw UsageError("periodic takes 2 or 3 booleans");
    for (std::size_t a = 0; a < periodic->size(); ++a) box.periodic[a] = (*periodic)[a];
  }
  if (shear_rate) box.set_shear(*shear_rate);
  for (int a = 0; a < 3; ++a) {
    if (!(box.lengths[a] > 0.0) || !std::isfinite(box.lengths[a])) throw UsageError("a box's lengths must be positive");
  }
  return box;
}

}  // namespace

void bind_frames(py::module_& m) {
  py::class_<Box>(m, "Box", R"(A periodic or bounded cell in LAMMPS's convention: origin lo, edge vectors
a = (Lx, 0, 0), b = (xy, Ly, 0), c = (xz, yz, Lz), which axes are periodic, and for a sheared
(Lees-Edwards) box its shear rate d(vx)/dy, whose tilt xy is then the images' offset. Lengths
in the frames' units.)")
      .def(py::init(&make_box), py::arg("lengths"), py::kw_only(), py::arg("lo") = py::none(), py::arg("xy") = 0.0,
           py::arg("xz") = 0.0, py::arg("yz") = 0.0, py::arg("periodic") = py::none(),
           py::arg("shear_rate") = py::none(),
           "Box(lengths, *, lo=(0, 0, 0), xy=0, xz=0, yz=0, periodic=(True, True, True), shear_rate=None): "
           "2 lengths for a 2D box (Lz 1); a shear_rate makes it a Lees-Edwards box.")
      .def_property(
          "lo", [](const Box& b) { return vec3(b.lo); },
          [](Box& b, const std::vector<double>& v) { b.lo = to_vec3(v, "lo", 0.0); })
      .def_property(
          "lengths", [](const Box& b) { return vec3(b.lengths); },
          [](Box& b, const std::vector<double>& v) { b.lengths = to_vec3(v, "lengths", 1.0); })
      .def_property_readonly("hi", [](const Box& b) { return vec3(b.hi()); })
      .def_readwrite("xy", &Box::xy)
      .def_readwrite("xz", &Box::xz)
      .def_readwrite("yz", &Box::yz)
      .def_property(
          "periodic", [](const Box& b) { return py::make_tuple(b.periodic[0], b.periodic[1], b.periodic[2]); },
          [](Box& b, const std::vector<bool>& p) {
            for (std::size_t a = 0; a < 3 && a < p.size(); ++a) b.periodic[a] = p[a];
          })
      .def_property_readonly("sheared", &Box::lees_edwards, "Whether it is a Lees-Edwards box")
      .def_property(
          "shear_rate", [](const Box& b) { return b.shear_rate; }, [](Box& b, double rate) { b.set_shear(rate); },
          "The Lees-Edwards shear rate d(vx)/dy of the images (setting it makes the box sheared)")
      .def_property_readonly(
          "offset", [](const Box& b) { return b.lees_edwards() ? b.xy : 0.0; },
          "The Lees-Edwards image offset along x (the tilt xy of a sheared box; 0 otherwise)")
      .def_property_readonly(
          "edges",
          [](const Box& b) {
            py::array_t<double> e({3, 3});
            const auto edges = b.edges();
            for (int i = 0; i < 3; ++i) {
              for (int j = 0; j < 3; ++j) e.mutable_at(i, j) = edges[i][j];
            }
            return e;
          },
          "The edge vectors a, b, c as rows")
      .def(py::self == py::self)
      .def("__repr__", [](const Box& b) {
        std::string s = "kin.Box(lengths=(" + join(std::vector<double>(b.lengths.begin(), b.lengths.end())) +
                        "), lo=(" + join(std::vector<double>(b.lo.begin(), b.lo.end())) + ")";
        if (b.triclinic())
          s += ", xy=" + format_number(b.xy) + ", xz=" + format_number(b.xz) + ", yz=" + format_number(b.yz);
        s += std::string(", periodic=(") + (b.periodic[0] ? "True" : "False") + ", " +
             (b.periodic[1] ? "True" : "False") + ", " + (b.periodic[2] ? "True" : "False") + ")";
        if (b.lees_edwards()) s += ", shear_rate=" + format_number(b.shear_rate);
        return s + ")";
      });

  py::class_<PyFrame>(m, "Frame", R"(One snapshot of grains: named columns (positions x y [z], velocities vx vy [vz],
radius, id, and what the analyses add), the box, the step and time, and the metadata.
frame["vx"] is a numpy view of the frame's memory for real and integer columns (writing
through it changes the frame; it stays valid while the column exists and the frame keeps its
size), a list for text columns. NaN marks a value that is missing; each analysis says how it
treats one.)")
      .def(py::init([](py::object positions, py::object velocities, py::object radii, py::object ids,
                       std::optional<Box> box, std::optional<int> dim, std::int64_t step, double time,
                       std::optional<py::dict> metadata) {
             auto f = std::make_unique<PyFrame>();
             const auto p = rows(positions, std::nullopt, "positions");
             const auto n = static_cast<std::size_t>(p.shape(0));
             f->frame.dim = dim.value_or(static_cast<int>(p.shape(1)));
             if (f->frame.dim != 2 && f->frame.dim != 3) throw UsageError("dim must be 2 or 3");
             if (!box) throw UsageError("give the frame's box: box=kin.Box(lengths, periodic=..., shear_rate=...)");
             f->frame.box = *box;
             f->frame.step = step;
             f->frame.time = time;
             f->frame.resize(n);
             const char* position_names[] = {"x", "y", "z"};
             const char* velocity_names[] = {"vx", "vy", "vz"};
             const auto put = [&](const py::array_t<double>& values, const char* const* names) {
               const auto cols = static_cast<int>(values.shape(1));
               for (int c = 0; c < cols && c < f->frame.dim; ++c) {
                 auto out = f->frame.add_real(names[c]);
                 for (std::size_t i = 0; i < n; ++i) out[i] = values.at(static_cast<py::ssize_t>(i), c);
               }
             };
             put(p, position_names);
             if (!velocities.is_none()) put(rows(velocities, n, "velocities"), velocity_names);
             if (!ids.is_none()) set_column(*f, "id", ids);
             if (!radii.is_none()) set_column(*f, "radius", radii);
             if (metadata) set_metadata(f->frame, *metadata);
             return f;
           }),
           py::arg("positions"), py::kw_only(), py::arg("velocities") = py::none(), py::arg("radii") = py::none(),
           py::arg("ids") = py::none(), py::arg("box") = py::none(), py::arg("dim") = py::none(), py::arg("step") = 0,
           py::arg("time") = std::numeric_limits<double>::quiet_NaN(), py::arg("metadata") = py::none(),
           "Frame(positions, *, velocities=None, radii=None, ids=None, box, dim=None, step=0, time=nan, "
           "metadata=None): positions and velocities of shape (N, 2) or (N, 3), radii and ids of shape (N,); the "
           "dimension from the positions' columns unless dim says it.")
      .def("__len__", [](const PyFrame& f) { return f.frame.size(); })
      .def_property_readonly(
          "columns",
          [](const PyFrame& f) {
            std::vector<std::string> names;
            for (const auto& c : f.frame.columns()) names.push_back(c.name);
            return names;
          },
          "The columns' names, in kin's stable order")
      .def("__contains__", [](const PyFrame& f, const std::string& name) { return f.frame.has(name); })
      .def(
          "__getitem__",
          [](py::object self, const std::string& name) { return column_values(self.cast<PyFrame&>(), name, self); },
          "A column: a numpy view of the frame's memory (real, integer), a list (text)")
      .def("__setitem__", &set_column, "Sets a column's values (made when missing)")
      .def(
          "add_column",
          [](py::object self, const std::string& name, py::handle values) {
            auto& f = self.cast<PyFrame&>();
            set_column(f, name, values);
            return column_values(f, name, self);
          },
          py::arg("name"), py::arg("values"),
          "Adds (or overwrites) a column from a numpy array or a list of strings; returns its view")
      .def("remove_column", [](PyFrame& f, const std::string& name) { f.frame.remove(name); })
      .def_property(
          "box", [](PyFrame& f) -> Box& { return f.frame.box; }, [](PyFrame& f, const Box& b) { f.frame.box = b; },
          py::return_value_policy::reference_internal, "The frame's box (changes to it change the frame)")
      .def_property(
          "step", [](const PyFrame& f) { return f.frame.step; }, [](PyFrame& f, std::int64_t s) { f.frame.step = s; })
      .def_property(
          "time", [](const PyFrame& f) { return f.frame.time; }, [](PyFrame& f, double t) { f.frame.time = t; },
          "The frame's time (NaN when its input had none)")
      .def_property_readonly("dim", [](const PyFrame& f) { return f.frame.dim; })
      .def_property(
          "metadata",
          [](const PyFrame& f) {
            py::dict d;
            for (const auto& [k, v] : f.frame.meta.entries()) d[py::str(k)] = metadata_value(v);
            return d;
          },
          [](PyFrame& f, const py::dict& d) { set_metadata(f.frame, d); },
          "The frame's metadata as a dict (a copy: set it whole): numbers as int or float, else str")
      .def_property_readonly(
          "resolved",
          [](const PyFrame& f) {
            py::dict d;
            for (const auto& [k, r] : f.resolved) d[py::str(k)] = py::make_tuple(r.value, r.source);
            return d;
          },
          "What the analyses resolved on this frame, {name: (value, where it came from)}: shear_rate, "
          "cutoff, diameter")
      .def_property_readonly(
          "source", [](const PyFrame& f) { return py::make_tuple(f.identity, f.index); },
          "(input identity, index in that input) of a frame read by kin.read; ('', -1) for one made in Python")
      .def(
          "copy", [](const PyFrame& f) { return PyFrame(f); }, "A copy with its own memory")
      .def("__eq__", [](const PyFrame& a, const PyFrame& b) { return a.frame == b.frame; })
      .def("__repr__", [](const PyFrame& f) {
        return "<kin.Frame step " + std::to_string(f.frame.step) + ", " + std::to_string(f.frame.size()) + " grains, " +
               std::to_string(f.frame.dim) + "D, " + std::to_string(f.frame.columns().size()) + " columns>";
      });
}

}  // namespace kin::python
