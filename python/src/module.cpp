// The `ssv._ssv` extension module: thin pybind11 glue over the toolkit's libraries. Every
// long call runs with the GIL released; its progress callback re-acquires the GIL briefly to
// poll PyErr_CheckSignals (Ctrl+C) and to call the user's progress(stage, fraction).
#include <pybind11/pybind11.h>

#include "python_glue.h"
#include "ssv/approx/approximate.h"

namespace py = pybind11;

PYBIND11_MODULE(_ssv, m) {
  m.doc() =
      "SSV Toolkit: swept sphere volumes (Kim et al.) from triangle meshes, distance queries "
      "and rigid-body simulation. Use the `ssv` package, not this module.";
  m.attr("APPROXIMATION_VERSION") = ssv::approx::kApproximationVersion;
  ssv::python::bindMesh(m);
  ssv::python::bindApproximation(m);
  ssv::python::bindQueries(m);
  ssv::python::bindSimulate(m);
  // Workers abandoned on Ctrl+C end (at their next progress poll) before the interpreter does.
  py::module_::import("atexit").attr("register")(py::cpp_function([] {
    py::gil_scoped_release release;
    ssv::python::waitForWorkers();
  }));
}
