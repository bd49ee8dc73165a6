// buoysim.fit: `buoysim fit` from Python, on a fit file or on a dict with a fit file's keys.
#pragma once

#include <pybind11/pybind11.h>

namespace buoysim::python {

void bindFit(pybind11::module_& module);

}  // namespace buoysim::python
