// The Python module `enskog`: the library's runs and kinetic theory, wrapped; nothing
// here simulates or computes anything itself.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/version.hpp"

namespace py = pybind11;

PYBIND11_MODULE(enskog, m) {
  m.doc() = R"doc(enskog: granular-gas simulations (soft-sphere DEM, event-driven hard spheres) and
the kinetic-theory closures of two-fluid models.

  cfg = enskog.Config.from_dict({"system": {"model": "hard", "n_particles": 108, "phi": 0.3},
                                 "run": {"equilibration_time": 5.0, "time": 20.0}})
  result = enskog.run(cfg)            # Result: .summary (dict), .timeseries (numpy arrays)
  enskog.theory.g0("ma_ahmadi", [0.1, 0.3, 0.5])

Config, run, Result, read_csv, Error; theory (closures, g0, ...). Bad input raises
enskog.Error (a ValueError) whose message names the key and the allowed values.)doc";
  m.attr("__version__") = enskog::version;
  m.attr("git_version") = enskog::git_version;

  // enskog::Error -> enskog.Error(ValueError) with the same message and the offending key
  // (.key, None where the message names it only in words). The type object lives as long
  // as the interpreter, in the module.
  static py::handle error_type = PyErr_NewExceptionWithDoc(
      "enskog.Error", "Bad input to enskog: the message names the key and what is allowed.", PyExc_ValueError, nullptr);
  if (error_type.ptr() == nullptr) throw py::error_already_set();
  m.attr("Error") = error_type;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const enskog::Error& e) {
      try {
        py::object error = py::reinterpret_borrow<py::object>(error_type)(e.what());
        error.attr("key") = e.key().empty() ? py::object(py::none()) : py::object(py::str(e.key()));
        PyErr_SetObject(error_type.ptr(), error.ptr());
      } catch (py::error_already_set& inner) {
        inner.restore();
      }
    }
  });

  enskog::python::bind_run(m);
  auto theory = m.def_submodule("theory");
  enskog::python::bind_theory(theory);
  // So that `import enskog.theory` and `from enskog.theory import g0` work too.
  py::module_::import("sys").attr("modules")["enskog.theory"] = theory;
}
