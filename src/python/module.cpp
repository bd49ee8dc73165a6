// The extension module buoysim._buoysim; the package buoysim (buoysim/__init__.py) is its face.
#include <pybind11/pybind11.h>

#include "python/py_assess.hpp"
#include "python/py_fit.hpp"
#include "python/py_run.hpp"
#include "python/py_scene.hpp"
#include "python/py_study.hpp"
#include "study/usage_error.hpp"

PYBIND11_MODULE(_buoysim, module) {
  module.doc() = "buoysim: a moored navigation buoy (Driscoll & Nahon 1996), simulated and rendered headlessly";
  // Bad input outside a scene file (an output folder holding another run's outputs).
  pybind11::register_exception<buoysim::study::UsageError>(module, "UsageError", PyExc_ValueError);
  buoysim::python::bindScene(module);
  buoysim::python::bindRun(module);
  buoysim::python::bindStudy(module);
  buoysim::python::bindFit(module);
  buoysim::python::bindAssess(module);
}
