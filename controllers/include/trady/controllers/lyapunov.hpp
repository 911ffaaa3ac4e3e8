#pragma once
// Continuous-time Lyapunov equation AᵀX + XA + Q = 0 for the small systems of flight control.

#include <Eigen/Core>

namespace trady {

/// Largest state dimension solve_continuous_lyapunov() accepts (its cost grows as n⁶).
inline constexpr int kMaxLyapunovDimension = 24;

/// X with AᵀX + XA + Q = 0, by the Kronecker form (I⊗Aᵀ + Aᵀ⊗I) vec X = −vec Q solved with a
/// partially pivoted LU; X is returned symmetrised when Q is symmetric. For Hurwitz A and Q ⪰ 0,
/// X ⪰ 0 is the cost-to-go matrix of ẋ = Ax.
/// @throws std::invalid_argument if A is not square, Q does not match it, n > kMaxLyapunovDimension
/// or an entry is not finite.
/// @throws std::runtime_error if the equation is singular (A has eigenvalues λ_i + λ_j ≈ 0).
Eigen::MatrixXd solve_continuous_lyapunov(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                          const Eigen::Ref<const Eigen::MatrixXd>& q);

}  // namespace trady
