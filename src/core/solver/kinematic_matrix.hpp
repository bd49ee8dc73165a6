// The Jacobian, and the Newton matrices built from it, of a second-order block chain
// (OdeProblem::kinematicBlockSize): blocks i = 0..N-1 of 2k unknowns [q (k), v (k)] with
// dq/dt = v, and dv_i/dt depending on blocks i-1, i, i+1 only. In every such matrix the q rows
// of each block are qq I (on its own q) + qv I (on its own v), with the same two scalars for
// all blocks: the Jacobian J has qq = 0, qv = 1, and CVODE's Newton matrix I - gamma J has
// qq = 1, qv = -gamma. The v rows hold general k-by-k blocks towards the three neighbours.
// That set is closed under the operations CVODE's direct linear solver interface performs
// (zero, copy, c A + I, c A + B), so it is stored as two scalars plus 6 k^2 numbers per
// block: a quarter of the 6-by-6-block band storage for k = 3. No SUNDIALS type appears here.
// With a head reach, block 0's v rows also depend on block 2 (o = 3): a rigid body at the head
// of the chain (its orientation in block 0, its padeye in block 1) carries the pull of the
// element from its padeye to the line's first free node (block 2), through its mass matrix.
#pragma once

#include <vector>

namespace buoysim {

class KinematicMatrix {
 public:
  // Blocks: o = 0, 1, 2 for the neighbour j = i - 1 + o.
  static constexpr int kNeighbours = 3;
  // o = 3 at i = 0 with a head reach: block 0 by block 2.
  static constexpr int kHeadReach = 3;

  KinematicMatrix(int blocks, int half, bool headReach = false);

  int blocks() const { return blocks_; }
  int half() const { return half_; }
  int dimension() const { return 2 * half_ * blocks_; }
  bool headReach() const { return headReach_; }
  // The neighbour slots o = 0 .. neighbours(i) - 1 of block i's rows.
  int neighbours(int i) const { return i == 0 && headReach_ ? kNeighbours + 1 : kNeighbours; }

  // The q rows' two scalars (see above).
  double qq = 0.0;
  double qv = 0.0;

  // d(dv_i/dt)/dq_j and d(dv_i/dt)/dv_j for j = i - 1 + o: k-by-k, row-major. The blocks
  // beyond the chain's ends (o = 0 at i = 0, o = 2 at i = N-1) stay zero. o = kHeadReach
  // only at i = 0 of a matrix with a head reach (and at least 3 blocks).
  double* vq(int i, int o) { return &values_[offset(i, o)]; }
  double* vv(int i, int o) { return &values_[offset(i, o) + half_ * half_]; }
  const double* vq(int i, int o) const { return &values_[offset(i, o)]; }
  const double* vv(int i, int o) const { return &values_[offset(i, o) + half_ * half_]; }

  void setZero();
  void copyFrom(const KinematicMatrix& other);         // same shape
  void scaleAddIdentity(double c);                      // A = c A + I
  void scaleAdd(double c, const KinematicMatrix& other);  // A = c A + B, same shape
  void multiply(const double* x, double* y) const;      // y = A x
  // Entry (row, column) of the full 2kN-square matrix, zero outside the structure.
  double element(int row, int column) const;

 private:
  int offset(int i, int o) const {
    return (o == kHeadReach ? kNeighbours * blocks_ : kNeighbours * i + o) * 2 * half_ * half_;
  }

  int blocks_;
  int half_;
  bool headReach_;
  std::vector<double> values_;
};

}  // namespace buoysim
