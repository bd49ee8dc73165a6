#include "core/solver/kinematic_matrix.hpp"

#include <algorithm>
#include <stdexcept>

namespace buoysim {

KinematicMatrix::KinematicMatrix(int blocks, int half, bool headReach)
    : blocks_(blocks), half_(half), headReach_(headReach) {
  if (blocks < 1 || half < 1) throw std::invalid_argument("KinematicMatrix: blocks and half must be positive");
  if (headReach && blocks < 3) throw std::invalid_argument("KinematicMatrix: a head reach needs at least 3 blocks");
  values_.assign(static_cast<size_t>((kNeighbours * blocks + (headReach ? 1 : 0)) * 2 * half * half), 0.0);
}

void KinematicMatrix::setZero() {
  qq = qv = 0.0;
  std::fill(values_.begin(), values_.end(), 0.0);
}

void KinematicMatrix::copyFrom(const KinematicMatrix& other) {
  qq = other.qq;
  qv = other.qv;
  std::copy(other.values_.begin(), other.values_.end(), values_.begin());
}

void KinematicMatrix::scaleAddIdentity(double c) {
  qq = c * qq + 1.0;
  qv = c * qv;
  for (double& value : values_) value *= c;
  for (int i = 0; i < blocks_; ++i) {
    double* own = vv(i, 1);
    for (int r = 0; r < half_; ++r) own[r * half_ + r] += 1.0;
  }
}

void KinematicMatrix::scaleAdd(double c, const KinematicMatrix& other) {
  qq = c * qq + other.qq;
  qv = c * qv + other.qv;
  for (size_t m = 0; m < values_.size(); ++m) values_[m] = c * values_[m] + other.values_[m];
}

void KinematicMatrix::multiply(const double* x, double* y) const {
  const int k = half_, width = 2 * half_;
  for (int i = 0; i < blocks_; ++i) {
    const double* xq = x + width * i;
    double* yq = y + width * i;
    for (int r = 0; r < k; ++r) yq[r] = qq * xq[r] + qv * xq[k + r];
    double* yv = yq + k;
    std::fill(yv, yv + k, 0.0);
    for (int o = 0; o < neighbours(i); ++o) {
      const int j = i - 1 + o;
      if (j < 0 || j >= blocks_) continue;
      const double* q = vq(i, o);
      const double* v = vv(i, o);
      const double* xj = x + width * j;
      for (int r = 0; r < k; ++r)
        for (int c = 0; c < k; ++c) yv[r] += q[r * k + c] * xj[c] + v[r * k + c] * xj[k + c];
    }
  }
}

double KinematicMatrix::element(int row, int column) const {
  const int width = 2 * half_;
  const int i = row / width, j = column / width;
  const int r = row % width, c = column % width;
  if (r < half_) {  // a q row
    if (i != j || c % half_ != r) return 0.0;
    return c < half_ ? qq : qv;
  }
  const int o = j - i + 1;
  if (o < 0 || o >= neighbours(i)) return 0.0;
  const double* block = c < half_ ? vq(i, o) : vv(i, o);
  return block[(r - half_) * half_ + c % half_];
}

}  // namespace buoysim
