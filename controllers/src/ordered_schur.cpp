#include "trady/controllers/ordered_schur.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace trady {
namespace {

struct Block {
  Eigen::Index start;
  Eigen::Index size;  // 1 or 2
};

std::vector<Block> diagonal_blocks(const Eigen::MatrixXd& t) {
  std::vector<Block> blocks;
  const Eigen::Index n = t.rows();
  for (Eigen::Index i = 0; i < n;) {
    const Eigen::Index size = (i + 1 < n && t(i + 1, i) != 0.0) ? 2 : 1;
    blocks.push_back({i, size});
    i += size;
  }
  return blocks;
}

// Real part of the eigenvalues of a diagonal block (for a 2×2 block the pair is complex).
double block_real_part(const Eigen::MatrixXd& t, const Block& b) {
  return b.size == 1 ? t(b.start, b.start) : 0.5 * (t(b.start, b.start) + t(b.start + 1, b.start + 1));
}

// Exchanges the adjacent diagonal blocks T11 (p×p at `start`) and T22 (q×q right after it).
// With A11 X − X A22 = −A12, the columns of [X; I] span the invariant subspace of the pair that
// belongs to A22; an orthogonal basis of it (from QR) moves A22's eigenvalues to the top.
void swap_blocks(Eigen::MatrixXd& t, Eigen::MatrixXd& u, Eigen::Index start, Eigen::Index p, Eigen::Index q) {
  const Eigen::Index m = p + q;
  const Eigen::MatrixXd a11 = t.block(start, start, p, p);
  const Eigen::MatrixXd a12 = t.block(start, start + p, p, q);
  const Eigen::MatrixXd a22 = t.block(start + p, start + p, q, q);
  // (I_q ⊗ A11 − A22ᵀ ⊗ I_p) vec X = −vec A12
  Eigen::MatrixXd sylvester = Eigen::MatrixXd::Zero(p * q, p * q);
  for (Eigen::Index j = 0; j < q; ++j) {
    sylvester.block(j * p, j * p, p, p) += a11;
    for (Eigen::Index l = 0; l < q; ++l) sylvester.block(j * p, l * p, p, p).diagonal().array() -= a22(l, j);
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(sylvester);
  if (!lu.isInvertible()) {
    throw std::runtime_error("ordered_real_schur: cannot swap two diagonal blocks with equal eigenvalues");
  }
  const Eigen::VectorXd rhs = -a12.reshaped();
  const Eigen::VectorXd x = lu.solve(rhs);
  Eigen::MatrixXd basis(m, q);
  basis.topRows(p) = x.reshaped(p, q);
  basis.bottomRows(q).setIdentity();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis);
  const Eigen::MatrixXd rotation = qr.householderQ() * Eigen::MatrixXd::Identity(m, m);

  const Eigen::Index n = t.rows();
  t.middleRows(start, m) = (rotation.transpose() * t.middleRows(start, m)).eval();
  t.middleCols(start, m) = (t.middleCols(start, m) * rotation).eval();
  u.middleCols(start, m) = (u.middleCols(start, m) * rotation).eval();

  // The block below the new leading q×q block must now vanish; it is set to zero exactly so that
  // the block structure stays readable from the subdiagonal.
  const double leftover = t.block(start + q, start, p, q).norm();
  const double scale = t.block(start, start, m, m).norm();
  if (leftover > 1e3 * std::numeric_limits<double>::epsilon() * (1.0 + scale) * static_cast<double>(n)) {
    throw std::runtime_error("ordered_real_schur: a block swap was too ill-conditioned (residual " +
                             std::to_string(leftover) + "); eigenvalues of neighbouring blocks are too close");
  }
  t.block(start + q, start, p, q).setZero();
  // Everything strictly below the quasi-triangle is zero by construction; clean rounding noise.
  for (Eigen::Index c = start; c < start + m; ++c) {
    for (Eigen::Index r = c + 2; r < n; ++r) t(r, c) = 0.0;
  }
}

}  // namespace

OrderedSchur ordered_real_schur(const Eigen::Ref<const Eigen::MatrixXd>& a) {
  if (a.rows() == 0 || a.rows() != a.cols()) {
    throw std::invalid_argument("ordered_real_schur: the matrix must be square and non-empty (got " +
                                std::to_string(a.rows()) + "×" + std::to_string(a.cols()) + ")");
  }
  if (!a.allFinite()) throw std::invalid_argument("ordered_real_schur: the matrix has a NaN or infinite entry");
  const Eigen::RealSchur<Eigen::MatrixXd> schur(a);
  if (schur.info() != Eigen::Success) {
    throw std::runtime_error("ordered_real_schur: the real Schur iteration did not converge");
  }
  OrderedSchur result{schur.matrixT(), schur.matrixU(), 0};
  // Bubble every stable block upwards past the unstable ones (at most n²/2 swaps).
  bool swapped = true;
  while (swapped) {
    swapped = false;
    const std::vector<Block> blocks = diagonal_blocks(result.t);
    for (std::size_t k = 1; k < blocks.size(); ++k) {
      const Block& upper = blocks[k - 1];
      const Block& lower = blocks[k];
      if (block_real_part(result.t, upper) >= 0.0 && block_real_part(result.t, lower) < 0.0) {
        swap_blocks(result.t, result.u, upper.start, upper.size, lower.size);
        swapped = true;
        break;
      }
    }
  }
  for (const Block& b : diagonal_blocks(result.t)) {
    if (block_real_part(result.t, b) < 0.0) result.stable_dimension += static_cast<int>(b.size);
  }
  return result;
}

}  // namespace trady
