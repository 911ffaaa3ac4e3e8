#pragma once
// Seeded random matrices for the property tests (deterministic for a given seed).

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace trady::test {

class MatrixSource {
 public:
  explicit MatrixSource(std::uint64_t seed) : engine_(seed) {}

  /// Entries drawn from N(0, σ²).
  Eigen::MatrixXd gaussian(Eigen::Index rows, Eigen::Index cols, double sigma = 1.0) {
    std::normal_distribution<double> normal(0.0, sigma);
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j) {
      for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = normal(engine_);
    }
    return m;
  }

  /// Symmetric positive definite: GᵀG + shift·I.
  Eigen::MatrixXd positive_definite(Eigen::Index n, double shift = 0.1) {
    const Eigen::MatrixXd g = gaussian(n, n);
    return g.transpose() * g + shift * Eigen::MatrixXd::Identity(n, n);
  }

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace trady::test
