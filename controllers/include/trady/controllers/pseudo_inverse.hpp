#pragma once
// Moore–Penrose pseudo-inverse by singular value decomposition (equation:Qinv).

#include <Eigen/Core>

namespace trady {

/// Singular values at or below this are treated as zero (the makers' allocation uses 1e-4).
inline constexpr double kDefaultPseudoInverseTolerance = 1e-4;

/// A pseudo-inverse together with what the decomposition revealed about the matrix.
struct PseudoInverse {
  Eigen::MatrixXd matrix;           ///< A⁺ (cols(A) × rows(A))
  Eigen::VectorXd singular_values;  ///< σ_1 ≥ σ_2 ≥ … ≥ 0 of A
  int rank = 0;                     ///< number of σ_i > tolerance
};

/// A⁺ = V Σ⁺ Uᵀ from the SVD A = U Σ Vᵀ, with 1/σ_i replaced by 0 for σ_i ≤ tolerance (an absolute
/// threshold, in the units of A's entries). For a full-row-rank allocation matrix Q (equation:Qinv),
/// Q⁺ w is the least-norm thrust vector that produces the wrench w exactly.
/// @throws std::invalid_argument if A is empty or not finite, or tolerance < 0.
PseudoInverse pseudo_inverse(const Eigen::Ref<const Eigen::MatrixXd>& a,
                             double tolerance = kDefaultPseudoInverseTolerance);

}  // namespace trady
