#include "core/solver/kinematic_block_solver.hpp"

#include <Eigen/Dense>
#include <Eigen/StdVector>
#include <nvector/nvector_serial.h>

#include "core/solver/kinematic_sunmatrix.hpp"

#include <cmath>
#include <new>
#include <stdexcept>
#include <type_traits>
#include <variant>
#include <vector>

namespace buoysim {

namespace {

// K = k, the coordinates per node (2 here; 1 and 3 for other chains), as a template
// parameter so the blocks are fixed-size Eigen matrices.
template <int K>
struct Content {
  using Block = Eigen::Matrix<double, K, K>;
  using BlockVector = Eigen::Matrix<double, K, 1>;
  static constexpr int half = K;
  int blocks = 0;
  double gamma = 0.0;   // -qv / qq of the Newton matrix
  double qqInverse = 1.0;
  // Factorisation of the reduced matrix S: inverse pivots D_i^-1, multipliers L_i = S_{i,i-1}
  // D_{i-1}^-1, and the super-diagonal blocks S_{i,i+1}; plus M_vq for the right-hand side.
  std::vector<Block, Eigen::aligned_allocator<Block>> pivotInverse, lower, upper;
  std::vector<Block, Eigen::aligned_allocator<Block>> mvqDiag, mvqLower, mvqUpper;  // M_vq(i, i), (i, i-1), (i, i+1)
  std::vector<BlockVector, Eigen::aligned_allocator<BlockVector>> work;
  // A head reach (KinematicMatrix): S_02, and M_vq(0, 2) for the right-hand side. Eliminating
  // block 0 from block 1's rows then changes S_12 by -L_1 S_02 and fills in nothing else.
  bool headReach = false;
  Block headFar = Block::Zero(), mvqHeadFar = Block::Zero();
  long lastFlag = 0;

  void resize(int blockCount, bool reach) {
    blocks = blockCount;
    headReach = reach;
    for (auto* blocksOf : {&pivotInverse, &lower, &upper, &mvqDiag, &mvqLower, &mvqUpper})
      blocksOf->assign(blocks, Block::Zero());
    work.assign(blocks, BlockVector::Zero());
  }
};

template <int K>
Content<K>* content(SUNLinearSolver solver) {
  return static_cast<Content<K>*>(solver->content);
}

// The reduced block S_ij = M_vv(i, j) + gamma M_vq(i, j), and M_vq(i, j) / qq for the
// right-hand side (j = i - 1 + o).
template <int K>
typename Content<K>::Block reducedBlock(const KinematicMatrix& a, const Content<K>& c, int i, int o,
                                        typename Content<K>::Block& mvq) {
  using RowMajorBlock = Eigen::Matrix<double, K, K, Eigen::RowMajor>;
  const Eigen::Map<const RowMajorBlock> vq(a.vq(i, o));
  mvq = c.qqInverse * vq;
  return Eigen::Map<const RowMajorBlock>(a.vv(i, o)) + c.gamma * vq;
}

// Inverts a pivot block; false if it is singular or not finite. A 3-by-3 block [X, Y, Z] is
// inverted through the Schur complement of its (X, Z) part: a block that does not couple Y
// to X and Z then gives exactly the 2-by-2 inverse of the vertical plane and 1 / M_YY, so a
// line that stays in the X-Z plane is solved exactly as the 2-D chain was.
template <int K>
bool invertBlock(const Eigen::Matrix<double, K, K>& block, Eigen::Matrix<double, K, K>& inverse) {
  bool invertible = false;
  double determinant = 0.0;
  if constexpr (K == 3) {
    Eigen::Matrix2d plane, planeInverse;
    plane << block(0, 0), block(0, 2), block(2, 0), block(2, 2);
    plane.computeInverseAndDetWithCheck(planeInverse, determinant, invertible, 0.0);
    if (!invertible || !std::isfinite(determinant)) return false;
    const Eigen::Vector2d toY(block(0, 1), block(2, 1));    // the plane's rows, Y column
    const Eigen::RowVector2d fromY(block(1, 0), block(1, 2));  // the Y row, the plane's columns
    const Eigen::Vector2d planeInverseToY = planeInverse * toY;
    const Eigen::RowVector2d fromYPlaneInverse = fromY * planeInverse;
    const double schur = block(1, 1) - fromY * planeInverseToY;
    if (!(schur != 0.0 && std::isfinite(schur))) return false;
    const Eigen::Matrix2d planePart = planeInverse + (planeInverseToY / schur) * fromYPlaneInverse;
    const Eigen::Vector2d yColumn = -planeInverseToY / schur;
    const Eigen::RowVector2d yRow = -fromYPlaneInverse / schur;
    inverse << planePart(0, 0), yColumn(0), planePart(0, 1),  //
        yRow(0), 1.0 / schur, yRow(1),                         //
        planePart(1, 0), yColumn(1), planePart(1, 1);
    return inverse.allFinite();
  } else {
    block.computeInverseAndDetWithCheck(inverse, determinant, invertible, 0.0);
    return invertible && std::isfinite(determinant);
  }
}

SUNLinearSolver_Type getType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID getId(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver) { return SUNLS_SUCCESS; }
template <int K>
sunindextype lastFlag(SUNLinearSolver solver) {
  return content<K>(solver)->lastFlag;
}

// Factors M's reduced matrix into c; 0, or the 1-based block whose pivot is singular (-1 for
// unusable q rows).
template <int K>
long factorReduced(Content<K>& c, const KinematicMatrix& a) {
  using Block = typename Content<K>::Block;
  if (!(a.qq != 0.0 && std::isfinite(a.qq) && std::isfinite(a.qv))) return -1;
  if (a.headReach() != c.headReach || a.blocks() != c.blocks) return -1;
  // q rows qq x_q + qv x_v = b_q: x_q = (b_q - qv x_v) / qq, and gamma = -qv / qq (M = I - gamma J
  // has qq = 1, qv = -gamma).
  c.qqInverse = 1.0 / a.qq;
  c.gamma = -a.qv * c.qqInverse;
  for (int i = 0; i < c.blocks; ++i) {
    Block diagonal = reducedBlock(a, c, i, 1, c.mvqDiag[i]);
    if (i > 0) {
      const Block subDiagonal = reducedBlock(a, c, i, 0, c.mvqLower[i]);
      c.lower[i] = subDiagonal * c.pivotInverse[i - 1];
      diagonal -= c.lower[i] * c.upper[i - 1];
    }
    c.upper[i] = i + 1 < c.blocks ? reducedBlock(a, c, i, 2, c.mvqUpper[i]) : Block::Zero();
    if (c.headReach && i == 0) c.headFar = reducedBlock(a, c, 0, KinematicMatrix::kHeadReach, c.mvqHeadFar);
    if (c.headReach && i == 1) c.upper[1] -= c.lower[1] * c.headFar;
    if (!invertBlock<K>(diagonal, c.pivotInverse[i])) return i + 1;
  }
  return 0;
}

template <int K>
int setup(SUNLinearSolver solver, SUNMatrix matrix) {
  Content<K>& c = *content<K>(solver);
  const long flag = factorReduced<K>(c, kinematicMatrixOf(matrix));
  c.lastFlag = flag < 0 ? 1 : flag;
  return flag == 0 ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;  // recoverable: CVODE retries with a smaller step
}

// Solves M x = b with the factors in c (x and b full 2kN vectors; they may not alias).
template <int K>
void solveFactored(Content<K>& c, const double* rhs, double* out) {
  using BlockVector = typename Content<K>::BlockVector;
  auto qPart = [&](const double* v, int i) { return Eigen::Map<const BlockVector>(v + 2 * K * i); };
  auto vPart = [&](const double* v, int i) { return Eigen::Map<const BlockVector>(v + 2 * K * i + K); };
  // Forward: y_i = r_i - L_i y_{i-1}, with r_i = b_v - M_vq b_q / qq over the block's neighbours.
  for (int i = 0; i < c.blocks; ++i) {
    BlockVector r = vPart(rhs, i) - c.mvqDiag[i] * qPart(rhs, i);
    if (i > 0) r -= c.mvqLower[i] * qPart(rhs, i - 1) + c.lower[i] * c.work[i - 1];
    if (i + 1 < c.blocks) r -= c.mvqUpper[i] * qPart(rhs, i + 1);
    if (c.headReach && i == 0) r -= c.mvqHeadFar * qPart(rhs, 2);
    c.work[i] = r;
  }
  // Backward: x_v,i = D_i^-1 (y_i - S_{i,i+1} x_v,i+1); then x_q = b_q / qq + gamma x_v.
  for (int i = c.blocks - 1; i >= 0; --i) {
    BlockVector y = c.work[i];
    if (i + 1 < c.blocks) y -= c.upper[i] * c.work[i + 1];
    if (c.headReach && i == 0) y -= c.headFar * c.work[2];
    c.work[i] = c.pivotInverse[i] * y;
  }
  for (int i = 0; i < c.blocks; ++i) {
    Eigen::Map<BlockVector> q(out + 2 * K * i), v(out + 2 * K * i + K);
    v = c.work[i];
    q = c.qqInverse * qPart(rhs, i) + c.gamma * c.work[i];
  }
}

template <int K>
int solve(SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  solveFactored<K>(*content<K>(solver), N_VGetArrayPointer(b), N_VGetArrayPointer(x));
  return SUNLS_SUCCESS;
}

template <int K>
int freeSolver(SUNLinearSolver solver) {
  if (solver == nullptr) return SUNLS_SUCCESS;
  delete content<K>(solver);
  solver->content = nullptr;
  SUNLinSolFreeEmpty(solver);
  return SUNLS_SUCCESS;
}

template <int K>
SUNLinearSolver makeSolver(int blocks, bool headReach, SUNContext context) {
  SUNLinearSolver solver = SUNLinSolNewEmpty(context);
  if (solver == nullptr) return nullptr;
  auto* c = new (std::nothrow) Content<K>;
  if (c == nullptr) {
    SUNLinSolFreeEmpty(solver);
    return nullptr;
  }
  c->resize(blocks, headReach);
  solver->content = c;
  solver->ops->gettype = getType;
  solver->ops->getid = getId;
  solver->ops->initialize = initialize;
  solver->ops->setup = setup<K>;
  solver->ops->solve = solve<K>;
  solver->ops->lastflag = lastFlag<K>;
  solver->ops->free = freeSolver<K>;
  return solver;
}

}  // namespace

struct KinematicBlockFactorisation::Factors {
  std::variant<Content<1>, Content<2>, Content<3>> content;
};

KinematicBlockFactorisation::KinematicBlockFactorisation(int blocks, int half, bool headReach)
    : factors_(std::make_unique<Factors>()) {
  if (blocks < (headReach ? 3 : 1) || half < 1 || half > 3)
    throw std::invalid_argument(
        "kinematic block factorisation: expected blocks >= 1 (3 with a head reach) and 1 <= half <= 3");
  if (half == 1) factors_->content.emplace<Content<1>>();
  if (half == 2) factors_->content.emplace<Content<2>>();
  if (half == 3) factors_->content.emplace<Content<3>>();
  std::visit([blocks, headReach](auto& c) { c.resize(blocks, headReach); }, factors_->content);
}

KinematicBlockFactorisation::~KinematicBlockFactorisation() = default;

bool KinematicBlockFactorisation::factor(const KinematicMatrix& matrix) {
  return std::visit(
      [&matrix](auto& c) {
        constexpr int K = std::remove_reference_t<decltype(c)>::half;
        return factorReduced<K>(c, matrix) == 0;
      },
      factors_->content);
}

void KinematicBlockFactorisation::solve(const double* b, double* x) {
  std::visit(
      [b, x](auto& c) {
        constexpr int K = std::remove_reference_t<decltype(c)>::half;
        solveFactored<K>(c, b, x);
      },
      factors_->content);
}

SUNLinearSolver makeKinematicBlockSolver(int blocks, int blockHalf, bool headReach, SUNContext context) {
  if (blocks < (headReach ? 3 : 1)) return nullptr;
  switch (blockHalf) {
    case 1: return makeSolver<1>(blocks, headReach, context);
    case 2: return makeSolver<2>(blocks, headReach, context);
    case 3: return makeSolver<3>(blocks, headReach, context);
    default: return nullptr;
  }
}

}  // namespace buoysim
