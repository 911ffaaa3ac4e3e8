#pragma once
// Continuous-time algebraic Riccati equation (CARE) for LQR/LQI gain design.

#include <Eigen/Core>

namespace trady {

/// Stopping rules of the Newton (Kleinman) refinement.
struct CareOptions {
  /// Stop once the relative residual (see care_relative_residual) is below this.
  double tolerance = 1e-12;
  /// Upper bound on Kleinman–Newton steps after the initial solution.
  int max_newton_iterations = 50;
  /// Hamiltonian eigenvalues with |Re λ| ≤ this × ‖H‖ count as lying on the imaginary axis.
  double imaginary_axis_tolerance = 1e-10;
};

/// The stabilising solution of a CARE and how well it satisfies the equation.
struct CareSolution {
  Eigen::MatrixXd p;                       ///< P = Pᵀ ⪰ 0 (n × n)
  Eigen::MatrixXd k;                       ///< K = R⁻¹(BᵀP + Sᵀ) (m × n); u = −Kx is optimal
  double relative_residual = 0.0;          ///< of the returned P
  double initial_relative_residual = 0.0;  ///< of the initial (Schur or given-gain) solution
  int newton_iterations = 0;               ///< Kleinman–Newton steps taken
};

/// Solves AᵀP + PA − (PB + S)R⁻¹(BᵀP + Sᵀ) + Q = 0 for the stabilising P (A − BK Hurwitz), which
/// minimises ∫ xᵀQx + 2xᵀSu + uᵀRu dt for ẋ = Ax + Bu. Method: the stable invariant subspace of the
/// Hamiltonian [Ā −BR⁻¹Bᵀ; −Q̄ −Āᵀ] (Ā = A − BR⁻¹Sᵀ, Q̄ = Q − SR⁻¹Sᵀ) from an ordered real Schur
/// form gives P₀ = U₂₁U₁₁⁻¹; Kleinman–Newton steps (one Lyapunov solve each) then refine it until
/// the relative residual is below options.tolerance or stops decreasing. S may be empty (no cross term).
/// @throws std::invalid_argument on inconsistent sizes, non-finite entries, asymmetric Q, R not
/// symmetric positive definite, or (A, B) not stabilisable (the message names the mode).
/// @throws std::runtime_error if no stabilising solution exists (Hamiltonian eigenvalues on the
/// imaginary axis, e.g. (Q, A) has an undetectable mode there) or none could be computed.
CareSolution solve_care(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                        const Eigen::Ref<const Eigen::MatrixXd>& q, const Eigen::Ref<const Eigen::MatrixXd>& r,
                        const Eigen::Ref<const Eigen::MatrixXd>& s, const CareOptions& options = {});
/// solve_care without a cross term (S = 0).
CareSolution solve_care(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                        const Eigen::Ref<const Eigen::MatrixXd>& q, const Eigen::Ref<const Eigen::MatrixXd>& r,
                        const CareOptions& options = {});

/// Kleinman–Newton iteration from a stabilising gain K₀ (A − BK₀ Hurwitz): P_j solves
/// (A − BK_j)ᵀP + P(A − BK_j) + Q − SK_j − K_jᵀSᵀ + K_jᵀRK_j = 0, then K_{j+1} = R⁻¹(BᵀP_j + Sᵀ).
/// Converges monotonically to the stabilising solution. S may be empty.
/// @throws std::invalid_argument as solve_care, and if K₀ has the wrong size or does not stabilise.
CareSolution kleinman_newton(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                             const Eigen::Ref<const Eigen::MatrixXd>& q, const Eigen::Ref<const Eigen::MatrixXd>& r,
                             const Eigen::Ref<const Eigen::MatrixXd>& s,
                             const Eigen::Ref<const Eigen::MatrixXd>& initial_gain, const CareOptions& options = {});

/// ‖AᵀP + PA − (PB + S)R⁻¹(BᵀP + Sᵀ) + Q‖_F / ‖Q‖_F (when Q = 0, divided instead by the largest
/// Frobenius norm of the other terms, or 1). S may be empty.
double care_relative_residual(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                              const Eigen::Ref<const Eigen::MatrixXd>& q, const Eigen::Ref<const Eigen::MatrixXd>& r,
                              const Eigen::Ref<const Eigen::MatrixXd>& s, const Eigen::Ref<const Eigen::MatrixXd>& p);

/// Popov–Belevitch–Hautus test: every eigenvalue λ of A with Re λ ≥ 0 has rank [A − λI, B] = n
/// (smallest singular value > tolerance × max(1, ‖[A B]‖)).
bool is_stabilisable(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                     double tolerance = 1e-9);

/// max Re λ(M) (the spectral abscissa); M is Hurwitz iff this is < 0.
double spectral_abscissa(const Eigen::Ref<const Eigen::MatrixXd>& m);

}  // namespace trady
