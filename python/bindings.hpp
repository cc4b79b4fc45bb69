// The parts of the enskog Python module, one function per concept (module.cpp calls them).
#pragma once

#include <pybind11/pybind11.h>

namespace enskog::python {

namespace py = pybind11;

// enskog.Config, enskog.Result, enskog.run, enskog.read_csv (run.cpp).
void bind_run(py::module_& m);
// enskog.theory: the closures and transport coefficients, vectorised (theory.cpp).
void bind_theory(py::module_& theory);

}  // namespace enskog::python
