// The extension module kin._kin; the package kin (python/kin/__init__.py) is its Python face.
#include "bindings.hpp"

PYBIND11_MODULE(_kin, m) {
  m.doc() = "kin's C++ library: frames, readers and writers, analyses, statistics, the DEM";
  kin::python::bind_errors(m);
  kin::python::bind_frames(m);
  kin::python::bind_io(m);
  kin::python::bind_analyses(m);
  kin::python::bind_tables(m);
  kin::python::bind_statistics(m);
  kin::python::bind_shear(m);
  kin::python::bind_strain(m);
}
