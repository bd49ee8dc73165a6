// numpy arrays over C++ buffers. A buffer held by a Python object (a buoysim.Run) is shared,
// not copied: the array's base keeps its owner alive, and it is read-only.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "core/frame.hpp"

namespace buoysim::python {

// A read-only view of data[0 .. product(shape)) owned by owner.
inline pybind11::array_t<double> sharedArray(const std::vector<double>& data, std::vector<pybind11::ssize_t> shape,
                                             const pybind11::handle& owner) {
  pybind11::array_t<double> array(shape, data.data(), owner);
  pybind11::detail::array_proxy(array.ptr())->flags &= ~pybind11::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return array;
}

// A copy (for small values that own no buffer of their own).
inline pybind11::array_t<double> vectorArray(const std::vector<double>& values) {
  return pybind11::array_t<double>(static_cast<pybind11::ssize_t>(values.size()), values.data());
}

// (n_nodes, 3): X, Y, Z down.
inline pybind11::array_t<double> nodePositions(const Frame& frame) {
  const auto n = static_cast<pybind11::ssize_t>(frame.nodeCount());
  pybind11::array_t<double> positions({n, pybind11::ssize_t{3}});
  auto view = positions.mutable_unchecked<2>();
  for (pybind11::ssize_t i = 0; i < n; ++i) {
    view(i, 0) = frame.nodeX_m[i];
    view(i, 1) = frame.nodeY_m[i];
    view(i, 2) = frame.nodeZ_m[i];
  }
  return positions;
}

}  // namespace buoysim::python
