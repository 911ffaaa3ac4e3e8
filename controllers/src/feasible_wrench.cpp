#include "trady/controllers/feasible_wrench.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace trady {
namespace {

void check_inputs(const Eigen::Matrix3Xd& columns, double lambda_max_n, const Eigen::Vector3d& offset,
                  const InscribedBallOptions& options) {
  if (!std::isfinite(lambda_max_n) || lambda_max_n < 0.0) {
    throw std::invalid_argument("inscribed_ball: lambda_max must be a finite thrust >= 0 N, got " +
                                std::to_string(lambda_max_n));
  }
  if (!columns.allFinite()) {
    throw std::invalid_argument("inscribed_ball: every column must be finite (check the rotor directions)");
  }
  if (!offset.allFinite()) {
    throw std::invalid_argument("inscribed_ball: the offset must be finite (check the mass and gravity)");
  }
  if (!(options.parallel_tolerance >= 0.0 && options.parallel_tolerance < 1.0)) {
    throw std::invalid_argument("inscribed_ball: parallel_tolerance must lie in [0, 1), got " +
                                std::to_string(options.parallel_tolerance));
  }
}

int numerical_rank(const Eigen::Matrix3Xd& columns, double relative_tolerance,
                   Eigen::JacobiSVD<Eigen::Matrix3Xd>& svd) {
  if (columns.cols() == 0) return 0;
  svd.compute(columns, Eigen::ComputeFullU);
  const Eigen::Vector3d sigma = [&] {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    s.head(svd.singularValues().size()) = svd.singularValues();
    return s;
  }();
  if (sigma(0) <= 0.0) return 0;
  const double threshold = std::max(relative_tolerance, 16.0 * std::numeric_limits<double>::epsilon()) * sigma(0);
  int rank = 0;
  for (int k = 0; k < 3; ++k) rank += sigma(k) > threshold ? 1 : 0;
  return rank;
}

// The flat case (rank < 3): no ball of positive radius fits. Radius 0 when the offset lies in the span
// of the columns, otherwise minus its distance to that span.
InscribedBall flat_zonotope(const Eigen::Vector3d& offset, int rank, const Eigen::JacobiSVD<Eigen::Matrix3Xd>& svd) {
  InscribedBall ball;
  ball.rank = rank;
  Eigen::Vector3d in_span = Eigen::Vector3d::Zero();
  if (rank > 0) {
    const Eigen::MatrixXd basis = svd.matrixU().leftCols(rank);
    in_span = basis * (basis.transpose() * offset);
  }
  const Eigen::Vector3d away = offset - in_span;
  const double distance = away.norm();
  const double scale = std::max(1.0, offset.norm());
  if (distance > 1e-12 * scale) {
    ball.radius = -distance;
    ball.normal = away / distance;  // offset + radius·normal is the nearest point of the span
  }
  return ball;
}

}  // namespace

double zonotope_support(const Eigen::Matrix3Xd& columns, double lambda_max_n, const Eigen::Vector3d& direction) {
  double support = 0.0;
  for (Eigen::Index k = 0; k < columns.cols(); ++k) {
    support += std::max(0.0, lambda_max_n * direction.dot(columns.col(k)));
  }
  return support;
}

InscribedBall inscribed_ball(const Eigen::Matrix3Xd& columns, double lambda_max_n, const Eigen::Vector3d& offset,
                             const InscribedBallOptions& options) {
  check_inputs(columns, lambda_max_n, offset, options);
  Eigen::JacobiSVD<Eigen::Matrix3Xd> svd;
  const int rank = numerical_rank(columns, options.parallel_tolerance, svd);
  if (rank < 3) return flat_zonotope(offset, rank, svd);

  InscribedBall ball;
  ball.rank = rank;
  ball.radius = std::numeric_limits<double>::infinity();
  const Eigen::Index n = columns.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const Eigen::Vector3d ci = columns.col(i);
      const Eigen::Vector3d cj = columns.col(j);
      const Eigen::Vector3d cross = ci.cross(cj);
      const double length = cross.norm();
      if (length <= options.parallel_tolerance * ci.norm() * cj.norm() || length == 0.0) continue;
      const Eigen::Vector3d h = cross / length;
      for (const double orientation : {1.0, -1.0}) {
        const Eigen::Vector3d normal = orientation * h;
        const double distance = zonotope_support(columns, lambda_max_n, normal) - normal.dot(offset);
        ++ball.normals_tested;
        if (distance < ball.radius) {
          ball.radius = distance;
          ball.normal = normal;
        }
      }
    }
  }
  return ball;
}

GuaranteedWrench guaranteed_wrench(const RotorConfiguration& rotors, double mass_kg, CounterTorque counter_torque,
                                   double gravity_mps2, const InscribedBallOptions& options) {
  if (!std::isfinite(mass_kg) || mass_kg <= 0.0) {
    throw std::invalid_argument("guaranteed_wrench: the mass must be a finite value > 0 kg, got " +
                                std::to_string(mass_kg));
  }
  if (!std::isfinite(gravity_mps2) || gravity_mps2 <= 0.0) {
    throw std::invalid_argument("guaranteed_wrench: gravity must be a finite value > 0 m/s^2, got " +
                                std::to_string(gravity_mps2));
  }
  const double lambda_max_n = rotors.max_thrust_n();
  GuaranteedWrench wrench;
  wrench.force = inscribed_ball(rotors.translational_allocation(), lambda_max_n,
                                Eigen::Vector3d(0.0, 0.0, mass_kg * gravity_mps2), options);
  wrench.torque =
      inscribed_ball(rotors.rotational_allocation(counter_torque), lambda_max_n, Eigen::Vector3d::Zero(), options);
  return wrench;
}

}  // namespace trady
