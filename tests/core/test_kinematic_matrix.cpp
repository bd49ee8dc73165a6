// KinematicMatrix's operations (those CVODE's direct linear solver interface performs)
// against the same operations on its dense form.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/solver/kinematic_matrix.hpp"

namespace buoysim {
namespace {

// A matrix with distinct entries everywhere in its structure.
KinematicMatrix filled(int blocks, int half, double seed, bool headReach = false) {
  KinematicMatrix m(blocks, half, headReach);
  m.qq = 0.5 + seed;
  m.qv = -1.5 * seed;
  for (int i = 0; i < blocks; ++i)
    for (int o = 0; o < m.neighbours(i); ++o) {
      const int j = i - 1 + o;
      if (j < 0 || j >= blocks) continue;
      for (int e = 0; e < half * half; ++e) {
        m.vq(i, o)[e] = std::sin(seed + 0.37 * (i + 3 * o + 11 * e));
        m.vv(i, o)[e] = std::cos(seed + 0.53 * (i + 5 * o + 7 * e));
      }
    }
  return m;
}

std::vector<double> dense(const KinematicMatrix& m) {
  const int n = m.dimension();
  std::vector<double> a(static_cast<size_t>(n * n));
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) a[r * n + c] = m.element(r, c);
  return a;
}

void expectDenseEqual(const KinematicMatrix& m, const std::vector<double>& expected) {
  const std::vector<double> actual = dense(m);
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t e = 0; e < actual.size(); ++e) EXPECT_NEAR(actual[e], expected[e], 1e-15) << "entry " << e;
}

TEST(KinematicMatrix, QRowsAreScalarMultiplesOfTheIdentity) {
  const KinematicMatrix m = filled(4, 3, 0.2);
  EXPECT_EQ(m.element(6 + 1, 6 + 1), m.qq);
  EXPECT_EQ(m.element(6 + 1, 6 + 3 + 1), m.qv);
  EXPECT_EQ(m.element(6 + 1, 6 + 3 + 2), 0.0);
  EXPECT_EQ(m.element(6 + 1, 0 + 3 + 1), 0.0);  // no q-row coupling between blocks
  EXPECT_EQ(m.element(6 + 4, 6 * 3), 0.0);      // block 1 does not reach block 3
}

TEST(KinematicMatrix, AHeadReachCouplesBlockZeroToBlockTwoOnly) {
  const KinematicMatrix m = filled(4, 3, 0.2, true);
  EXPECT_EQ(m.element(3, 2 * 6), m.vq(0, KinematicMatrix::kHeadReach)[0]);      // v row of block 0, q of block 2
  EXPECT_EQ(m.element(5, 2 * 6 + 5), m.vv(0, KinematicMatrix::kHeadReach)[8]);  // its last entry
  EXPECT_NE(m.element(5, 2 * 6 + 5), 0.0);
  EXPECT_EQ(m.element(2 * 6 + 3, 0), 0.0);  // block 2 does not reach back to block 0
  EXPECT_EQ(m.element(3, 3 * 6), 0.0);      // nor block 0 to block 3
}

TEST(KinematicMatrix, OperationsMatchTheDenseForm) {
  for (int variant = 0; variant < 6; ++variant) {
    const int half = 1 + variant % 3;
    const bool headReach = variant >= 3;
    const int blocks = 5;
    KinematicMatrix a = filled(blocks, half, 0.3, headReach);
    const KinematicMatrix b = filled(blocks, half, 1.1, headReach);
    const int n = a.dimension();
    const std::vector<double> denseA = dense(a), denseB = dense(b);

    std::vector<double> x(n), y(n);
    for (int m = 0; m < n; ++m) x[m] = 1.0 + 0.1 * m;
    a.multiply(x.data(), y.data());
    for (int r = 0; r < n; ++r) {
      double expected = 0.0;
      for (int c = 0; c < n; ++c) expected += denseA[r * n + c] * x[c];
      EXPECT_NEAR(y[r], expected, 1e-13) << "row " << r;
    }

    KinematicMatrix scaled(blocks, half, headReach);
    scaled.copyFrom(a);
    scaled.scaleAddIdentity(-0.7);
    std::vector<double> expected = denseA;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) expected[r * n + c] = -0.7 * denseA[r * n + c] + (r == c ? 1.0 : 0.0);
    expectDenseEqual(scaled, expected);

    a.scaleAdd(2.5, b);
    for (size_t e = 0; e < expected.size(); ++e) expected[e] = 2.5 * denseA[e] + denseB[e];
    expectDenseEqual(a, expected);

    a.setZero();
    expectDenseEqual(a, std::vector<double>(expected.size(), 0.0));
  }
}

}  // namespace
}  // namespace buoysim
