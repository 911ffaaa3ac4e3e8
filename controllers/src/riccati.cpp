#include "trady/controllers/riccati.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "trady/controllers/lyapunov.hpp"
#include "trady/controllers/ordered_schur.hpp"

namespace trady {
namespace {

std::string dims(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  return std::to_string(m.rows()) + "×" + std::to_string(m.cols());
}

// The problem data after validation; S is explicit (zero when none was given).
struct CareProblem {
  Eigen::MatrixXd a, b, q, r, s;
  Eigen::LLT<Eigen::MatrixXd> r_factor;
};

CareProblem validate(const char* who, const Eigen::Ref<const Eigen::MatrixXd>& a,
                     const Eigen::Ref<const Eigen::MatrixXd>& b, const Eigen::Ref<const Eigen::MatrixXd>& q,
                     const Eigen::Ref<const Eigen::MatrixXd>& r, const Eigen::Ref<const Eigen::MatrixXd>& s) {
  const std::string prefix = std::string(who) + ": ";
  const Eigen::Index n = a.rows();
  if (n == 0 || a.cols() != n) throw std::invalid_argument(prefix + "A must be square and non-empty, got " + dims(a));
  if (b.rows() != n || b.cols() == 0) {
    throw std::invalid_argument(prefix + "B must have " + std::to_string(n) + " rows (like A) and ≥ 1 column, got " +
                                dims(b));
  }
  const Eigen::Index m = b.cols();
  if (q.rows() != n || q.cols() != n) {
    throw std::invalid_argument(prefix + "Q must be " + std::to_string(n) + "×" + std::to_string(n) + ", got " +
                                dims(q));
  }
  if (r.rows() != m || r.cols() != m) {
    throw std::invalid_argument(prefix + "R must be " + std::to_string(m) + "×" + std::to_string(m) +
                                " (one row per input), got " + dims(r));
  }
  if (s.size() != 0 && (s.rows() != n || s.cols() != m)) {
    throw std::invalid_argument(prefix + "the cross term S must be " + std::to_string(n) + "×" + std::to_string(m) +
                                " or empty, got " + dims(s));
  }
  if (!a.allFinite() || !b.allFinite() || !q.allFinite() || !r.allFinite() || !s.allFinite()) {
    throw std::invalid_argument(prefix + "A, B, Q, R and S must have finite entries");
  }
  if ((q - q.transpose()).norm() > 1e-10 * (1.0 + q.norm())) {
    throw std::invalid_argument(prefix + "Q must be symmetric");
  }
  if ((r - r.transpose()).norm() > 1e-10 * (1.0 + r.norm())) {
    throw std::invalid_argument(prefix + "R must be symmetric");
  }
  CareProblem problem{a,
                      b,
                      0.5 * (q + q.transpose()),
                      0.5 * (r + r.transpose()),
                      s.size() == 0 ? Eigen::MatrixXd::Zero(n, m) : Eigen::MatrixXd(s),
                      {}};
  problem.r_factor.compute(problem.r);
  if (problem.r_factor.info() != Eigen::Success) {
    throw std::invalid_argument(prefix + "R must be positive definite (every input needs a positive weight)");
  }
  if (n > kMaxLyapunovDimension) {
    throw std::invalid_argument(prefix + "n = " + std::to_string(n) + " exceeds the supported " +
                                std::to_string(kMaxLyapunovDimension) + " states");
  }
  return problem;
}

// Names the first unstable mode that B cannot reach, if any.
std::optional<std::complex<double>> unreachable_unstable_mode(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                                              double tolerance) {
  const Eigen::Index n = a.rows();
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(a, false);
  Eigen::MatrixXd ab(n, n + b.cols());
  ab << a, b;
  const double scale = std::max(1.0, ab.norm());
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> lambda = eigen.eigenvalues()[i];
    if (lambda.real() < 0.0) continue;
    Eigen::MatrixXcd pbh = ab.cast<std::complex<double>>();
    pbh.leftCols(n).diagonal().array() -= lambda;
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(pbh);
    if (svd.singularValues()[n - 1] <= tolerance * scale) return lambda;
  }
  return std::nullopt;
}

Eigen::MatrixXd gain_from(const CareProblem& pr, const Eigen::MatrixXd& p) {
  return pr.r_factor.solve(pr.b.transpose() * p + pr.s.transpose());
}

double residual(const CareProblem& pr, const Eigen::MatrixXd& p) {
  const Eigen::MatrixXd pb_s = p * pr.b + pr.s;
  const Eigen::MatrixXd lyapunov_part = pr.a.transpose() * p + p * pr.a;
  const Eigen::MatrixXd quadratic_part = pb_s * pr.r_factor.solve(pb_s.transpose());
  const double absolute = (lyapunov_part - quadratic_part + pr.q).norm();
  double denominator = pr.q.norm();
  if (denominator == 0.0) denominator = std::max({lyapunov_part.norm(), quadratic_part.norm(), 1.0});
  return absolute / denominator;
}

// Kleinman–Newton from the gain `gain` (and, if given, the matrix P it came from). Keeps the best P
// seen; throws if there is none or it does not stabilise.
void refine(const CareProblem& pr, Eigen::MatrixXd gain, std::optional<Eigen::MatrixXd> initial_p,
            const CareOptions& options, CareSolution& out) {
  Eigen::MatrixXd best_p;
  double best_residual = std::numeric_limits<double>::infinity();
  if (initial_p) {
    best_p = *initial_p;
    best_residual = residual(pr, best_p);
    out.initial_relative_residual = best_residual;
  }
  int worse_in_a_row = 0;
  std::string stop_reason = "no Newton step was allowed (max_newton_iterations = 0)";
  for (int step = 0; step < options.max_newton_iterations && !(best_residual < options.tolerance); ++step) {
    const Eigen::MatrixXd closed_loop = pr.a - pr.b * gain;
    if (!(spectral_abscissa(closed_loop) < 0.0)) {
      stop_reason = "the gain of the last step does not stabilise A − BK";
      break;
    }
    const Eigen::MatrixXd sk = pr.s * gain;
    const Eigen::MatrixXd weight = pr.q - sk - sk.transpose() + gain.transpose() * pr.r * gain;
    Eigen::MatrixXd p;
    try {
      p = solve_continuous_lyapunov(closed_loop, 0.5 * (weight + weight.transpose()));
    } catch (const std::runtime_error& e) {
      stop_reason = std::string("a Newton step failed: ") + e.what();
      break;
    }
    ++out.newton_iterations;
    const double res = residual(pr, p);
    if (!std::isfinite(res)) break;
    if (!initial_p && out.newton_iterations == 1) out.initial_relative_residual = res;
    gain = gain_from(pr, p);
    if (res < best_residual) {
      best_residual = res;
      best_p = std::move(p);
      worse_in_a_row = 0;
    } else if (++worse_in_a_row >= 2 || best_residual < 1e-8) {
      break;  // no further improvement: rounding level reached
    }
  }
  if (best_p.size() == 0) {
    throw std::runtime_error("CARE: no stabilising solution was found; the Newton iteration could not start (" +
                             stop_reason + ")");
  }
  out.p = best_p;
  out.k = gain_from(pr, best_p);
  out.relative_residual = best_residual;
  const double abscissa = spectral_abscissa(pr.a - pr.b * out.k);
  if (!(abscissa < 0.0)) {
    throw std::runtime_error("CARE: the computed solution does not stabilise A − BK (spectral abscissa " +
                             std::to_string(abscissa) + "); no stabilising solution was found");
  }
}

void require_stabilisable(const char* who, const CareProblem& pr) {
  if (const auto mode = unreachable_unstable_mode(pr.a, pr.b, 1e-9)) {
    std::ostringstream message;
    message << who << ": (A, B) is not stabilisable: the mode λ = " << mode->real()
            << (mode->imag() < 0 ? " − " : " + ") << std::abs(mode->imag())
            << "i has Re λ ≥ 0 and B cannot reach it; add an input acting on it or fix A and B";
    throw std::invalid_argument(message.str());
  }
}

}  // namespace

double spectral_abscissa(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  if (m.rows() == 0 || m.rows() != m.cols()) {
    throw std::invalid_argument("spectral_abscissa: the matrix must be square and non-empty, got " + dims(m));
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(m, false);
  if (eigen.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  return eigen.eigenvalues().real().maxCoeff();
}

bool is_stabilisable(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                     double tolerance) {
  if (a.rows() == 0 || a.cols() != a.rows() || b.rows() != a.rows()) {
    throw std::invalid_argument("is_stabilisable: A must be square and B must have as many rows, got A " + dims(a) +
                                ", B " + dims(b));
  }
  return !unreachable_unstable_mode(a, b, tolerance).has_value();
}

double care_relative_residual(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                              const Eigen::Ref<const Eigen::MatrixXd>& q, const Eigen::Ref<const Eigen::MatrixXd>& r,
                              const Eigen::Ref<const Eigen::MatrixXd>& s, const Eigen::Ref<const Eigen::MatrixXd>& p) {
  const CareProblem pr = validate("care_relative_residual", a, b, q, r, s);
  if (p.rows() != a.rows() || p.cols() != a.rows()) {
    throw std::invalid_argument("care_relative_residual: P must be " + std::to_string(a.rows()) + "×" +
                                std::to_string(a.rows()) + ", got " + dims(p));
  }
  return residual(pr, p);
}

CareSolution solve_care(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                        const Eigen::Ref<const Eigen::MatrixXd>& q, const Eigen::Ref<const Eigen::MatrixXd>& r,
                        const Eigen::Ref<const Eigen::MatrixXd>& s, const CareOptions& options) {
  const CareProblem pr = validate("solve_care", a, b, q, r, s);
  require_stabilisable("solve_care", pr);
  const Eigen::Index n = pr.a.rows();

  // Hamiltonian of the problem with the cross term folded in.
  const Eigen::MatrixXd r_inv_st = pr.r_factor.solve(pr.s.transpose());
  const Eigen::MatrixXd a_bar = pr.a - pr.b * r_inv_st;
  const Eigen::MatrixXd q_bar = pr.q - pr.s * r_inv_st;
  const Eigen::MatrixXd g = pr.b * pr.r_factor.solve(pr.b.transpose());
  Eigen::MatrixXd h(2 * n, 2 * n);
  h << a_bar, -g, -0.5 * (q_bar + q_bar.transpose()), -a_bar.transpose();

  const Eigen::EigenSolver<Eigen::MatrixXd> spectrum(h, false);
  const double closest_to_axis = spectrum.eigenvalues().real().cwiseAbs().minCoeff();
  if (!(closest_to_axis > options.imaginary_axis_tolerance * std::max(1.0, h.norm()))) {
    throw std::runtime_error(
        "solve_care: no stabilising solution: the Hamiltonian has eigenvalues on the imaginary axis (|Re λ| = " +
        std::to_string(closest_to_axis) + "); check that (Q, A) has no unobservable mode there");
  }
  const OrderedSchur schur = ordered_real_schur(h);
  if (schur.stable_dimension != n) {
    throw std::runtime_error("solve_care: the Hamiltonian has " + std::to_string(schur.stable_dimension) +
                             " stable eigenvalues instead of " + std::to_string(n) +
                             "; no stabilising solution was found");
  }
  const Eigen::MatrixXd u11 = schur.u.topLeftCorner(n, n);
  const Eigen::MatrixXd u21 = schur.u.bottomLeftCorner(n, n);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(u11.transpose());
  std::optional<Eigen::MatrixXd> initial_p;
  if (lu.rcond() > 1e3 * std::numeric_limits<double>::epsilon()) {
    const Eigen::MatrixXd p_transposed = lu.solve(u21.transpose());
    initial_p = 0.5 * (p_transposed + p_transposed.transpose());
  }
  if (!initial_p) {
    throw std::runtime_error(
        "solve_care: no stabilising solution: the stable subspace of the Hamiltonian has a singular upper block");
  }
  CareSolution out;
  refine(pr, gain_from(pr, *initial_p), initial_p, options, out);
  return out;
}

CareSolution solve_care(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                        const Eigen::Ref<const Eigen::MatrixXd>& q, const Eigen::Ref<const Eigen::MatrixXd>& r,
                        const CareOptions& options) {
  return solve_care(a, b, q, r, Eigen::MatrixXd(), options);
}

CareSolution kleinman_newton(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                             const Eigen::Ref<const Eigen::MatrixXd>& q, const Eigen::Ref<const Eigen::MatrixXd>& r,
                             const Eigen::Ref<const Eigen::MatrixXd>& s,
                             const Eigen::Ref<const Eigen::MatrixXd>& initial_gain, const CareOptions& options) {
  const CareProblem pr = validate("kleinman_newton", a, b, q, r, s);
  if (initial_gain.rows() != pr.b.cols() || initial_gain.cols() != pr.a.rows()) {
    throw std::invalid_argument("kleinman_newton: the initial gain must be " + std::to_string(pr.b.cols()) + "×" +
                                std::to_string(pr.a.rows()) + " (inputs × states), got " + dims(initial_gain));
  }
  const double abscissa = spectral_abscissa(pr.a - pr.b * initial_gain);
  if (!(abscissa < 0.0)) {
    throw std::invalid_argument(
        "kleinman_newton: the initial gain must stabilise A − BK₀, but its spectral abscissa is " +
        std::to_string(abscissa) + "; start from a stabilising gain (or use solve_care)");
  }
  CareSolution out;
  refine(pr, initial_gain, std::nullopt, options, out);
  return out;
}

}  // namespace trady
