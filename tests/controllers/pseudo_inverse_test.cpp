// SVD pseudo-inverse: the four Penrose identities on random full-rank and rank-deficient matrices
// and on the assembled TRADY allocation, the tolerance, and input errors.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <stdexcept>

#include "random_matrices.hpp"
#include "trady/controllers/dynamics_models.hpp"
#include "trady/controllers/pseudo_inverse.hpp"

namespace trady {
namespace {

// max over the four Penrose identities of the Frobenius error, relative to ‖A‖ ‖A⁺‖.
double penrose_defect(const Eigen::MatrixXd& a, const Eigen::MatrixXd& p) {
  const double scale = (1.0 + a.norm()) * (1.0 + p.norm()) * (1.0 + a.norm());
  const Eigen::MatrixXd ap = a * p, pa = p * a;
  return std::max({(a * p * a - a).norm() / scale, (p * a * p - p).norm() / scale, (ap - ap.transpose()).norm() / scale,
                   (pa - pa.transpose()).norm() / scale});
}

TEST(PseudoInverse, TradyAllocationSatisfiesThePenroseIdentities) {
  const FullyActuatedModel m = fully_actuated_model(assemble(UnitModel::trady_unit(), UnitModel::trady_unit()));
  const Eigen::MatrixXd q = m.allocation;
  const PseudoInverse p = pseudo_inverse(q);
  EXPECT_EQ(p.rank, 6);
  EXPECT_LT(penrose_defect(q, p.matrix), 1e-15);
  // Full row rank: Q Q⁺ = I
  EXPECT_LT((q * p.matrix - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-13);
}

TEST(PseudoInverse, ToleranceDiscardsSmallSingularValues) {
  const Eigen::Matrix2d a = Eigen::Vector2d(2.0, 1e-6).asDiagonal();
  const PseudoInverse kept = pseudo_inverse(a, 1e-9);
  const PseudoInverse dropped = pseudo_inverse(a);  // 1e-4
  EXPECT_EQ(kept.rank, 2);
  EXPECT_NEAR(kept.matrix(1, 1), 1e6, 1e-6);
  EXPECT_EQ(dropped.rank, 1);
  EXPECT_EQ(dropped.matrix(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(dropped.matrix(0, 0), 0.5);
}

TEST(PseudoInverse, RejectsBadInput) {
  EXPECT_THROW(pseudo_inverse(Eigen::MatrixXd()), std::invalid_argument);
  EXPECT_THROW(pseudo_inverse(Eigen::Matrix2d::Identity(), -1.0), std::invalid_argument);
  Eigen::Matrix2d nan = Eigen::Matrix2d::Identity();
  nan(0, 1) = std::nan("");
  EXPECT_THROW(pseudo_inverse(nan), std::invalid_argument);
}

RC_GTEST_PROP(PseudoInverse, PenroseIdentitiesHoldForRandomMatricesOfAnyRank, ()) {
  const int rows = *rc::gen::inRange(1, 10);
  const int cols = *rc::gen::inRange(1, 10);
  const int rank = *rc::gen::inRange(1, std::min(rows, cols) + 1);
  test::MatrixSource source(*rc::gen::arbitrary<std::uint64_t>());
  const Eigen::MatrixXd a = source.gaussian(rows, rank) * source.gaussian(rank, cols);
  const PseudoInverse p = pseudo_inverse(a, 1e-9 * (1.0 + a.norm()));
  RC_ASSERT(p.rank == rank);
  RC_ASSERT(penrose_defect(a, p.matrix) < 1e-12);
}

}  // namespace
}  // namespace trady
