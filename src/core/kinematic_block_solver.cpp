#include "kinematic_block_solver.hpp"

#include <Eigen/Dense>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_band.h>

#include <cmath>
#include <new>
#include <vector>

namespace buoysim {

namespace {

constexpr int kMaxHalf = 3;  // up to 3-D nodes
using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxHalf, kMaxHalf>;
using BlockVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxHalf, 1>;

struct Content {
  int blocks = 0;
  int half = 0;  // k
  double gamma = 0.0;
  // Factorisation of the reduced matrix S: inverse pivots D_i^-1, multipliers L_i = S_{i,i-1}
  // D_{i-1}^-1, and the super-diagonal blocks S_{i,i+1}; plus M_vq for the right-hand side.
  std::vector<Block> pivotInverse, lower, upper;
  std::vector<Block> mvqDiag, mvqLower, mvqUpper;  // M_vq(i, i), (i, i-1), (i, i+1)
  std::vector<BlockVector> work;
  long lastFlag = 0;
};

Content* content(SUNLinearSolver solver) { return static_cast<Content*>(solver->content); }

// Element (row, column) of block-pair (i, j): q part (part 0) or v part (part 1).
double element(SUNMatrix a, const Content& c, int i, int rowPart, int r, int j, int columnPart, int col) {
  const sunindextype row = static_cast<sunindextype>(2 * c.half * i + c.half * rowPart + r);
  const sunindextype column = static_cast<sunindextype>(2 * c.half * j + c.half * columnPart + col);
  return SM_ELEMENT_B(a, row, column);
}

Block reducedBlock(SUNMatrix a, const Content& c, int i, int j, Block& mvq) {
  Block s(c.half, c.half);
  mvq.resize(c.half, c.half);
  for (int r = 0; r < c.half; ++r)
    for (int col = 0; col < c.half; ++col) {
      mvq(r, col) = element(a, c, i, 1, r, j, 0, col);
      s(r, col) = element(a, c, i, 1, r, j, 1, col) + c.gamma * mvq(r, col);
    }
  return s;
}

SUNLinearSolver_Type getType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID getId(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver) { return SUNLS_SUCCESS; }
sunindextype lastFlag(SUNLinearSolver solver) { return content(solver)->lastFlag; }

int setup(SUNLinearSolver solver, SUNMatrix a) {
  Content& c = *content(solver);
  c.gamma = -element(a, c, 0, 0, 0, 0, 1, 0);  // M(q0, v0) = -gamma * 1
  Block unused;
  for (int i = 0; i < c.blocks; ++i) {
    Block diagonal = reducedBlock(a, c, i, i, c.mvqDiag[i]);
    if (i > 0) {
      const Block subDiagonal = reducedBlock(a, c, i, i - 1, c.mvqLower[i]);
      c.lower[i] = subDiagonal * c.pivotInverse[i - 1];
      diagonal -= c.lower[i] * c.upper[i - 1];
    }
    c.upper[i] = i + 1 < c.blocks ? reducedBlock(a, c, i, i + 1, c.mvqUpper[i]) : Block::Zero(c.half, c.half);
    const Eigen::FullPivLU<Block> lu(diagonal);
    if (!lu.isInvertible()) {
      c.lastFlag = i + 1;
      return SUNLS_LUFACT_FAIL;  // recoverable: CVODE retries with a smaller step
    }
    c.pivotInverse[i] = lu.inverse();
  }
  c.lastFlag = 0;
  return SUNLS_SUCCESS;
}

int solve(SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  Content& c = *content(solver);
  const double* rhs = N_VGetArrayPointer(b);
  double* out = N_VGetArrayPointer(x);
  const int k = c.half;
  auto qPart = [&](const double* v, int i) { return Eigen::Map<const BlockVector>(v + 2 * k * i, k); };
  auto vPart = [&](const double* v, int i) { return Eigen::Map<const BlockVector>(v + 2 * k * i + k, k); };
  // Forward: y_i = r_i - L_i y_{i-1}, with r_i = b_v - M_vq b_q over the block's neighbours.
  for (int i = 0; i < c.blocks; ++i) {
    BlockVector r = vPart(rhs, i) - c.mvqDiag[i] * qPart(rhs, i);
    if (i > 0) r -= c.mvqLower[i] * qPart(rhs, i - 1) + c.lower[i] * c.work[i - 1];
    if (i + 1 < c.blocks) r -= c.mvqUpper[i] * qPart(rhs, i + 1);
    c.work[i] = r;
  }
  // Backward: x_v,i = D_i^-1 (y_i - S_{i,i+1} x_v,i+1); then x_q = b_q + gamma x_v.
  for (int i = c.blocks - 1; i >= 0; --i) {
    BlockVector y = c.work[i];
    if (i + 1 < c.blocks) y -= c.upper[i] * c.work[i + 1];
    c.work[i] = c.pivotInverse[i] * y;
  }
  for (int i = 0; i < c.blocks; ++i) {
    Eigen::Map<BlockVector> q(out + 2 * k * i, k), v(out + 2 * k * i + k, k);
    v = c.work[i];
    q = qPart(rhs, i) + c.gamma * c.work[i];
  }
  return SUNLS_SUCCESS;
}

int freeSolver(SUNLinearSolver solver) {
  if (solver == nullptr) return SUNLS_SUCCESS;
  delete content(solver);
  solver->content = nullptr;
  SUNLinSolFreeEmpty(solver);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver makeKinematicBlockSolver(int blocks, int blockHalf, SUNContext context) {
  if (blocks < 1 || blockHalf < 1 || blockHalf > kMaxHalf) return nullptr;
  SUNLinearSolver solver = SUNLinSolNewEmpty(context);
  if (solver == nullptr) return nullptr;
  auto* c = new (std::nothrow) Content;
  if (c == nullptr) {
    SUNLinSolFreeEmpty(solver);
    return nullptr;
  }
  c->blocks = blocks;
  c->half = blockHalf;
  for (auto* blocksOf : {&c->pivotInverse, &c->lower, &c->upper, &c->mvqDiag, &c->mvqLower, &c->mvqUpper})
    blocksOf->assign(blocks, Block::Zero(blockHalf, blockHalf));
  c->work.assign(blocks, BlockVector::Zero(blockHalf));
  solver->content = c;
  solver->ops->gettype = getType;
  solver->ops->getid = getId;
  solver->ops->initialize = initialize;
  solver->ops->setup = setup;
  solver->ops->solve = solve;
  solver->ops->lastflag = lastFlag;
  solver->ops->free = freeSolver;
  return solver;
}

}  // namespace buoysim
