#pragma once
// Real Schur form with the stable eigenvalues (negative real part) ordered first.

#include <Eigen/Core>

namespace trady {

/// A = U T Uᵀ with U orthogonal and T upper quasi-triangular (1×1 and 2×2 diagonal blocks), ordered
/// so that every block with eigenvalues of negative real part comes before every other block.
/// The first stable_dimension columns of U then span the stable invariant subspace of A.
struct OrderedSchur {
  Eigen::MatrixXd t;         ///< quasi-triangular factor T
  Eigen::MatrixXd u;         ///< orthogonal factor U
  int stable_dimension = 0;  ///< number of eigenvalues (with multiplicity) with Re λ < 0
};

/// Eigen::RealSchur followed by reordering: adjacent diagonal blocks are exchanged by orthogonal
/// similarity transformations (Bai & Demmel's direct swap: a small Sylvester equation, then a QR
/// factorisation) until the stable blocks lead. A block counts as stable when the real part of its
/// eigenvalues is < 0; callers that need a margin from the imaginary axis check it themselves.
/// @throws std::invalid_argument if A is not square, empty or not finite.
/// @throws std::runtime_error if the Schur iteration does not converge or a swap is too
/// ill-conditioned to be carried out (eigenvalues of two blocks nearly equal).
OrderedSchur ordered_real_schur(const Eigen::Ref<const Eigen::MatrixXd>& a);

}  // namespace trady
