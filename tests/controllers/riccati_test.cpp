// Lyapunov, ordered Schur and CARE solvers: closed forms, random systems, error paths.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <string>

#include "random_matrices.hpp"
#include "trady/controllers/lyapunov.hpp"
#include "trady/controllers/ordered_schur.hpp"
#include "trady/controllers/riccati.hpp"

namespace trady {
namespace {

using test::MatrixSource;

Eigen::MatrixXd mat(std::initializer_list<std::initializer_list<double>> rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index i = 0;
  for (const auto& row : rows) {
    Eigen::Index j = 0;
    for (double v : row) m(i, j++) = v;
    ++i;
  }
  return m;
}

// ---------------------------------------------------------------- Lyapunov

TEST(Lyapunov, ScalarClosedForm) {
  // a x + x a + q = 0 → x = −q / (2a)
  const Eigen::MatrixXd x = solve_continuous_lyapunov(mat({{-3.0}}), mat({{4.0}}));
  EXPECT_NEAR(x(0, 0), 4.0 / 6.0, 1e-15);
}

TEST(Lyapunov, SingularEquationIsReported) {
  EXPECT_THROW(solve_continuous_lyapunov(mat({{0.0, 1.0}, {-1.0, 0.0}}), Eigen::MatrixXd::Identity(2, 2)),
               std::runtime_error);
  EXPECT_THROW(solve_continuous_lyapunov(Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(3, 3)),
               std::invalid_argument);
}

RC_GTEST_PROP(Lyapunov, ResidualIsSmallForRandomHurwitzMatrices, ()) {
  MatrixSource source(*rc::gen::arbitrary<std::uint64_t>());
  const int n = *rc::gen::inRange(1, 13);
  Eigen::MatrixXd a = source.gaussian(n, n);
  a.diagonal().array() -= spectral_abscissa(a) + source.uniform(0.1, 2.0);  // shift into the left half-plane
  const Eigen::MatrixXd q = source.positive_definite(n);
  const Eigen::MatrixXd x = solve_continuous_lyapunov(a, q);
  const double residual = (a.transpose() * x + x * a + q).norm() / q.norm();
  RC_ASSERT(residual < 1e-10);
  RC_ASSERT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(x).eigenvalues().minCoeff() > 0.0);
}

// ---------------------------------------------------------------- ordered Schur

// "" when s is an ordered real Schur factorisation of a, otherwise what is wrong with it.
std::string schur_defect(const Eigen::MatrixXd& a, const OrderedSchur& s) {
  const Eigen::Index n = a.rows();
  if ((s.u.transpose() * s.u - Eigen::MatrixXd::Identity(n, n)).norm() > 1e-12 * n) return "U is not orthogonal";
  if ((s.u * s.t * s.u.transpose() - a).norm() > 1e-11 * (1.0 + a.norm())) return "U T Uᵀ differs from A";
  for (Eigen::Index c = 0; c < n; ++c) {
    for (Eigen::Index r = c + 2; r < n; ++r) {
      if (s.t(r, c) != 0.0) return "T is not quasi-triangular";
    }
  }
  const Eigen::Index k = s.stable_dimension;
  if (k > 0 && Eigen::EigenSolver<Eigen::MatrixXd>(s.t.topLeftCorner(k, k)).eigenvalues().real().maxCoeff() >= 0.0) {
    return "an unstable eigenvalue is in the leading block";
  }
  if (k < n &&
      Eigen::EigenSolver<Eigen::MatrixXd>(s.t.bottomRightCorner(n - k, n - k)).eigenvalues().real().minCoeff() < 0.0) {
    return "a stable eigenvalue is in the trailing block";
  }
  const auto all = Eigen::EigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  if (k != (all.real().array() < 0.0).count()) return "stable_dimension is wrong";
  return "";
}

TEST(OrderedSchur, MovesTheStableEigenvalueOfATriangularMatrixToTheTop) {
  const Eigen::MatrixXd a = mat({{2.0, 1.0, 0.5}, {0.0, 1.0, 3.0}, {0.0, 0.0, -4.0}});
  const OrderedSchur s = ordered_real_schur(a);
  EXPECT_EQ(s.stable_dimension, 1);
  EXPECT_NEAR(s.t(0, 0), -4.0, 1e-12);
  // The first Schur vector is an eigenvector for −4.
  EXPECT_LT((a * s.u.col(0) + 4.0 * s.u.col(0)).norm(), 1e-12);
}

TEST(OrderedSchur, SwapsComplexPairsPastRealEigenvalues) {
  // eigenvalues 3, 1 ± 2i (unstable), −1 ± i, −2 (stable), mixed by a rotation
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(6, 6);
  d(0, 0) = 3.0;
  d.block(1, 1, 2, 2) = mat({{1.0, 2.0}, {-2.0, 1.0}});
  d.block(3, 3, 2, 2) = mat({{-1.0, 1.0}, {-1.0, -1.0}});
  d(5, 5) = -2.0;
  d(0, 5) = 0.7;
  d(1, 4) = -0.3;
  MatrixSource source(3);
  const Eigen::MatrixXd v = source.gaussian(6, 6) + 3.0 * Eigen::MatrixXd::Identity(6, 6);
  const Eigen::MatrixXd a = v * d * v.inverse();
  const OrderedSchur s = ordered_real_schur(a);
  EXPECT_EQ(s.stable_dimension, 3);
  EXPECT_EQ(schur_defect(a, s), "");
}

RC_GTEST_PROP(OrderedSchur, RandomMatricesAreFactoredAndOrdered, ()) {
  MatrixSource source(*rc::gen::arbitrary<std::uint64_t>());
  const int n = *rc::gen::inRange(1, 25);
  const Eigen::MatrixXd a = source.gaussian(n, n);
  const std::string defect = schur_defect(a, ordered_real_schur(a));
  RC_ASSERT(defect == "");
}

// ---------------------------------------------------------------- CARE

TEST(Care, ScalarClosedForm) {
  // 2aP − b²P²/r + q = 0 → P = r (a + √(a² + b²q/r)) / b²
  const double a = 1.5, b = 2.0, q = 3.0, r = 0.5;
  const CareSolution sol = solve_care(mat({{a}}), mat({{b}}), mat({{q}}), mat({{r}}));
  const double p = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
  EXPECT_NEAR(sol.p(0, 0), p, 1e-13 * p);
  EXPECT_NEAR(sol.k(0, 0), b * p / r, 1e-12);
  EXPECT_LT(sol.relative_residual, 1e-12);
}

TEST(Care, DoubleIntegratorClosedForm) {
  // P12 = √(q1 r), P22 = √(r (q2 + 2 P12)), P11 = P12 P22 / r, K = (P12, P22) / r
  const double q1 = 300.0, q2 = 1.0, r = 1.0;
  const CareSolution sol =
      solve_care(mat({{0.0, 1.0}, {0.0, 0.0}}), mat({{0.0}, {1.0}}), mat({{q1, 0.0}, {0.0, q2}}), mat({{r}}));
  const double p12 = std::sqrt(q1 * r), p22 = std::sqrt(r * (q2 + 2.0 * p12)), p11 = p12 * p22 / r;
  EXPECT_NEAR(sol.p(0, 0), p11, 1e-12 * p11);
  EXPECT_NEAR(sol.p(0, 1), p12, 1e-12 * p12);
  EXPECT_NEAR(sol.p(1, 1), p22, 1e-12 * p22);
  EXPECT_NEAR(sol.k(0, 0), p12 / r, 1e-11);
  EXPECT_NEAR(sol.k(0, 1), p22 / r, 1e-11);
  EXPECT_LT(sol.relative_residual, 1e-12);
}

TEST(Care, CrossTermEqualsTheShiftedProblem) {
  // With S, the CARE equals the one for Ā = A − BR⁻¹Sᵀ, Q̄ = Q − SR⁻¹Sᵀ; K = K̄ + R⁻¹Sᵀ.
  MatrixSource source(11);
  const Eigen::MatrixXd a = source.gaussian(4, 4), b = source.gaussian(4, 2);
  const Eigen::MatrixXd r = source.positive_definite(2, 1.0);
  const Eigen::MatrixXd s = 0.1 * source.gaussian(4, 2);
  const Eigen::MatrixXd q = source.positive_definite(4, 1.0) + s * r.inverse() * s.transpose();
  const CareSolution with_s = solve_care(a, b, q, r, s);
  const Eigen::MatrixXd r_inv_st = r.inverse() * s.transpose();
  const CareSolution shifted = solve_care(a - b * r_inv_st, b, q - s * r_inv_st, r);
  EXPECT_LT((with_s.p - shifted.p).norm(), 1e-10 * shifted.p.norm());
  EXPECT_LT((with_s.k - (shifted.k + r_inv_st)).norm(), 1e-10 * with_s.k.norm());
  EXPECT_LT(with_s.relative_residual, 1e-12);
  EXPECT_LT(spectral_abscissa(a - b * with_s.k), 0.0);
}

TEST(Care, UnstabilisableSystemIsRejectedNamingTheMode) {
  // x1 grows at rate 1 and the input only reaches x2.
  try {
    solve_care(mat({{1.0, 0.0}, {0.0, -1.0}}), mat({{0.0}, {1.0}}), Eigen::MatrixXd::Identity(2, 2), mat({{1.0}}));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not stabilisable"), std::string::npos) << what;
    EXPECT_NE(what.find("λ = 1"), std::string::npos) << what;
  }
  EXPECT_FALSE(is_stabilisable(mat({{1.0, 0.0}, {0.0, -1.0}}), mat({{0.0}, {1.0}})));
  EXPECT_TRUE(is_stabilisable(mat({{-1.0, 0.0}, {0.0, 1.0}}), mat({{0.0}, {1.0}})));
}

TEST(Care, UndetectableModeOnTheImaginaryAxisHasNoStabilisingSolution) {
  // An undamped oscillator with Q = 0: the Hamiltonian keeps the eigenvalues ±i.
  EXPECT_THROW(
      solve_care(mat({{0.0, 1.0}, {-1.0, 0.0}}), mat({{0.0}, {1.0}}), Eigen::MatrixXd::Zero(2, 2), mat({{1.0}})),
      std::runtime_error);
}

TEST(Care, RejectsInvalidWeights) {
  const Eigen::MatrixXd a = mat({{0.0, 1.0}, {0.0, 0.0}}), b = mat({{0.0}, {1.0}});
  EXPECT_THROW(solve_care(a, b, Eigen::MatrixXd::Identity(2, 2), mat({{0.0}})), std::invalid_argument);
  EXPECT_THROW(solve_care(a, b, mat({{1.0, 1.0}, {0.0, 1.0}}), mat({{1.0}})), std::invalid_argument);
  EXPECT_THROW(solve_care(a, b, Eigen::MatrixXd::Identity(3, 3), mat({{1.0}})), std::invalid_argument);
  EXPECT_THROW(
      kleinman_newton(a, b, Eigen::MatrixXd::Identity(2, 2), mat({{1.0}}), Eigen::MatrixXd(), mat({{-1.0, 0.0}})),
      std::invalid_argument);  // K₀ does not stabilise
}

struct RandomCare {
  Eigen::MatrixXd a, b, q, r;
};

RandomCare random_care(std::uint64_t seed, int n, int m) {
  MatrixSource source(seed);
  // Entries N(0, 1/n) keep the spectral radius of A near 1 whatever n is.
  return {source.gaussian(n, n, 1.0 / std::sqrt(static_cast<double>(n))), source.gaussian(n, m),
          source.positive_definite(n, 0.01), source.positive_definite(m, 0.1)};
}

// A solution much larger than the weights means a nearly unreachable mode: the CARE is then
// ill-conditioned and a residual relative to ‖Q‖ measures rounding in terms of size
// ‖PBR⁻¹BᵀP‖ ≫ ‖Q‖ rather than the solver. Such cases are checked with term_scaled_residual only.
bool well_conditioned(const RandomCare& c, const Eigen::MatrixXd& p) { return p.norm() <= 1e3 * c.q.norm(); }

// ‖Res‖ over the sum of the norms of the terms that make it up: the rounding-level measure.
double term_scaled_residual(const RandomCare& c, const Eigen::MatrixXd& p) {
  const Eigen::MatrixXd lyapunov_part = c.a.transpose() * p + p * c.a;
  const Eigen::MatrixXd quadratic_part = p * c.b * c.r.ldlt().solve(c.b.transpose() * p);
  return (lyapunov_part - quadratic_part + c.q).norm() / (lyapunov_part.norm() + quadratic_part.norm() + c.q.norm());
}

RC_GTEST_PROP(Care, RandomStabilisableSystemsAreSolvedToASmallResidual, ()) {
  const int n = *rc::gen::inRange(1, 13);
  const int m = *rc::gen::inRange(1, 5);
  const RandomCare c = random_care(*rc::gen::arbitrary<std::uint64_t>(), n, m);
  RC_PRE(is_stabilisable(c.a, c.b, 1e-6));
  const CareSolution sol = solve_care(c.a, c.b, c.q, c.r);
  RC_ASSERT(spectral_abscissa(c.a - c.b * sol.k) < 0.0);
  RC_ASSERT((sol.p - sol.p.transpose()).norm() == 0.0);
  RC_ASSERT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sol.p).eigenvalues().minCoeff() > 0.0);
  RC_ASSERT(std::abs(care_relative_residual(c.a, c.b, c.q, c.r, Eigen::MatrixXd(), sol.p) - sol.relative_residual) <=
            1e-3 * sol.relative_residual);
  if (sol.p.norm() <= 1e6 * c.q.norm()) RC_ASSERT(term_scaled_residual(c, sol.p) < 1e-11);
  if (well_conditioned(c, sol.p)) RC_ASSERT(sol.relative_residual < 1e-9);
}

RC_GTEST_PROP(Care, KleinmanFromAStabilisingGainReachesTheSameSolution, ()) {
  const int n = *rc::gen::inRange(1, 10);
  const int m = *rc::gen::inRange(1, 4);
  const RandomCare c = random_care(*rc::gen::arbitrary<std::uint64_t>(), n, m);
  RC_PRE(is_stabilisable(c.a, c.b, 1e-6));
  const CareSolution schur = solve_care(c.a, c.b, c.q, c.r);
  RC_PRE(well_conditioned(c, schur.p));
  // A stabilising but suboptimal gain: the LQR gain for other weights.
  const Eigen::MatrixXd k0 = solve_care(c.a, c.b, Eigen::MatrixXd::Identity(n, n), Eigen::MatrixXd::Identity(m, m)).k;
  const CareSolution newton = kleinman_newton(c.a, c.b, c.q, c.r, Eigen::MatrixXd(), k0);
  RC_ASSERT(newton.newton_iterations >= 1);
  RC_ASSERT(newton.relative_residual < 1e-9);
  RC_ASSERT((newton.p - schur.p).norm() < 1e-9 * schur.p.norm());
}

}  // namespace
}  // namespace trady
