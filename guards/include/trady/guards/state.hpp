#pragma once
// Vocabulary types for continuous states shared by guards and automata.

#include <Eigen/Core>

namespace trady {

/// A continuous state x of a location (dim n(ℓ)), or a discrete-variable vector.
using StateVector = Eigen::VectorXd;
/// Read-only view of a state; binds to StateVector and to mapped solver memory without a copy.
using ConstStateRef = Eigen::Ref<const Eigen::VectorXd>;
/// Writable view of a state (derivatives, in-place updates).
using StateRef = Eigen::Ref<Eigen::VectorXd>;

}  // namespace trady
