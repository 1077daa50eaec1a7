// kin's errors as Python exceptions with kin's one-line message: kin.Error (a ValueError: the
// data or a setting is wrong), kin.UsageError (the request is), kin.FileError (also an OSError:
// the system would not open, read or write a file).
#include <new>

#include "bindings.hpp"
#include "kin/error.hpp"

namespace kin::python {

void bind_errors(py::module_& m) {
  // Made once, kept for the life of the process (the translator below raises them).
  static PyObject* error = PyErr_NewExceptionWithDoc(
      "kin.Error", "kin's error: the input or a setting is wrong. The message names the file, line and frame.",
      PyExc_ValueError, nullptr);
  static PyObject* usage = PyErr_NewExceptionWithDoc(
      "kin.UsageError", "The request is wrong, not the data (a tool exits 2 for it).", error, nullptr);
  static PyObject* file =
      PyErr_NewExceptionWithDoc("kin.FileError", "A file the system would not open, read or write; an OSError too.",
                                py::make_tuple(py::handle(error), py::handle(PyExc_OSError)).release().ptr(), nullptr);
  m.add_object("Error", py::handle(error).inc_ref());
  m.add_object("UsageError", py::handle(usage).inc_ref());
  m.add_object("FileError", py::handle(file).inc_ref());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FileError& e) {
      PyErr_SetString(file, e.what());
    } catch (const UsageError& e) {
      PyErr_SetString(usage, e.what());
    } catch (const Error& e) {
      PyErr_SetString(error, e.what());
    }
  });
}

}  // namespace kin::python
