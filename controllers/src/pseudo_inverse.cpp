#include "trady/controllers/pseudo_inverse.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trady {

PseudoInverse pseudo_inverse(const Eigen::Ref<const Eigen::MatrixXd>& a, double tolerance) {
  if (a.size() == 0) throw std::invalid_argument("pseudo_inverse: the matrix is empty");
  if (!a.allFinite()) throw std::invalid_argument("pseudo_inverse: the matrix has a NaN or infinite entry");
  if (!(tolerance >= 0.0)) {
    throw std::invalid_argument("pseudo_inverse: the tolerance must be ≥ 0 (got " + std::to_string(tolerance) + ")");
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  PseudoInverse result;
  result.singular_values = svd.singularValues();
  Eigen::VectorXd inverted = Eigen::VectorXd::Zero(result.singular_values.size());
  for (Eigen::Index i = 0; i < inverted.size(); ++i) {
    if (result.singular_values[i] > tolerance) {
      inverted[i] = 1.0 / result.singular_values[i];
      ++result.rank;
    }
  }
  result.matrix = svd.matrixV() * inverted.asDiagonal() * svd.matrixU().transpose();
  return result;
}

}  // namespace trady
