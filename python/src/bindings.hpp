#pragma once
// The Python module's pieces (one file each) and what they share: a frame as Python holds it,
// and the exceptions kin's errors become.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "kin/defaults.hpp"
#include "kin/frame.hpp"
#include "kin/table.hpp"

namespace kin::python {

namespace py = pybind11;

// kin.Frame: kin's Frame, where it was read from (for the part record a statistic keeps, so
// that its table and merges are the tool's), and what the analyses resolved on it.
struct PyFrame {
  Frame frame;
  std::string identity;     // the content identity of its input ("" for a frame made in Python)
  std::int64_t index = -1;  // its index in that input
  std::string inputs;       // the "# inputs=" of the read that gave it
  std::string where;        // "INPUT: frame K", put before the message of an error about it
  std::map<std::string, Resolved> resolved;
};

void bind_errors(py::module_& m);
void bind_frames(py::module_& m);
void bind_io(py::module_& m);
void bind_analyses(py::module_& m);
void bind_tables(py::module_& m);
void bind_statistics(py::module_& m);
void bind_shear(py::module_& m);
void bind_strain(py::module_& m);

// The tools' --gdot as Python gives it: None (the frame's Lees-Edwards rate), a number, or
// "auto" (a least-squares fit of vx against y in each frame).
ShearRateChoice shear_rate_choice(const py::object& gdot, bool required);

// A table as Python builds a DataFrame of it: (metadata as [(key, value)], [(name, type,
// values)]), real and integer columns as numpy arrays, text ones as lists.
py::tuple table_to_python(const Table& table);

// Runs fn with the GIL released (the heavy calls: reading, the analyses, add): other Python
// threads run meanwhile. fn must not touch Python objects.
template <class Fn>
auto without_gil(Fn&& fn) {
  py::gil_scoped_release release;
  return fn();
}

}  // namespace kin::python
