#include "trady/controllers/lyapunov.hpp"

#include <Eigen/LU>
#include <limits>
#include <stdexcept>
#include <string>

namespace trady {

Eigen::MatrixXd solve_continuous_lyapunov(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                          const Eigen::Ref<const Eigen::MatrixXd>& q) {
  const Eigen::Index n = a.rows();
  if (n == 0 || a.cols() != n) {
    throw std::invalid_argument("solve_continuous_lyapunov: A must be square and non-empty (got " +
                                std::to_string(a.rows()) + "×" + std::to_string(a.cols()) + ")");
  }
  if (q.rows() != n || q.cols() != n) {
    throw std::invalid_argument("solve_continuous_lyapunov: Q must be " + std::to_string(n) + "×" + std::to_string(n) +
                                " like A (got " + std::to_string(q.rows()) + "×" + std::to_string(q.cols()) + ")");
  }
  if (n > kMaxLyapunovDimension) {
    throw std::invalid_argument("solve_continuous_lyapunov: n = " + std::to_string(n) + " exceeds " +
                                std::to_string(kMaxLyapunovDimension) + "; this dense solver is for small systems");
  }
  if (!a.allFinite() || !q.allFinite()) {
    throw std::invalid_argument("solve_continuous_lyapunov: A and Q must have finite entries");
  }
  // vec(AᵀX) = (I ⊗ Aᵀ) vec X and vec(XA) = (Aᵀ ⊗ I) vec X, column-major vec.
  const Eigen::Index nn = n * n;
  Eigen::MatrixXd kron = Eigen::MatrixXd::Zero(nn, nn);
  for (Eigen::Index j = 0; j < n; ++j) {
    kron.block(j * n, j * n, n, n) += a.transpose();
    for (Eigen::Index l = 0; l < n; ++l) {
      kron.block(j * n, l * n, n, n).diagonal().array() += a(l, j);
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(kron);
  const double reciprocal_condition = lu.rcond();
  if (!(reciprocal_condition > std::numeric_limits<double>::epsilon())) {
    throw std::runtime_error("solve_continuous_lyapunov: the equation is singular or nearly so (reciprocal condition " +
                             std::to_string(reciprocal_condition) + "); A has eigenvalues with λ_i + λ_j ≈ 0");
  }
  const Eigen::VectorXd rhs = -q.reshaped();
  const Eigen::VectorXd solution = lu.solve(rhs);
  Eigen::MatrixXd x = solution.reshaped(n, n);
  const double asymmetry = (q - q.transpose()).norm();
  if (asymmetry <= 1e-12 * (1.0 + q.norm())) x = (0.5 * (x + x.transpose())).eval();
  return x;
}

}  // namespace trady
