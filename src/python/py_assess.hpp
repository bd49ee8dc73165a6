// buoysim.assess: without a Dask client, `buoysim assess` itself (_assess_local); with one,
// buoysim/assessment.py drives the runs as tasks through _Assessment: the assessment loaded
// once, its runs and input files, one run made by index into its cache record (in a worker),
// a record kept in the driver's cache, and the report written from the cache as --merge does.
#pragma once

#include <pybind11/pybind11.h>

namespace buoysim::python {

void bindAssess(pybind11::module_& module);

}  // namespace buoysim::python
