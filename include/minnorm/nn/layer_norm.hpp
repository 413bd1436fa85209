// Layer normalization (Ba, Kiros, Hinton 2016) over the features of each column (sample):
// xhat = (z - mean(z)) / sqrt(var(z) + eps), y = gamma . xhat + beta (biased variance, as PyTorch).
// Backward: dxhat = gamma . dy, dz = inv_std (dxhat - mean(dxhat) - xhat mean(dxhat . xhat)).
#pragma once

#include <Eigen/Core>

namespace minnorm::nn {

// Z (w x B) is normalized in place into xhat; inv_std (1 x B) is stored for the backward pass.
// Whole-matrix passes, as few as possible: the layer is memory bound (Eigen's per-column
// expressions on 64 features cost more than the arithmetic), so nothing is written twice.
template <class DZ, class DI>
void layer_norm_normalize(const Eigen::MatrixBase<DZ>& Z_, const Eigen::MatrixBase<DI>& inv_std_,
                          typename DZ::Scalar eps) {
  using S = typename DZ::Scalar;
  auto& Z = const_cast<Eigen::MatrixBase<DZ>&>(Z_).derived();
  auto& inv_std = const_cast<Eigen::MatrixBase<DI>&>(inv_std_).derived();
  const S inv_w = S(1) / static_cast<S>(Z.rows());
  inv_std.array() = Z.array().colwise().sum() * inv_w;  // the mean, for now
  Z.rowwise() -= inv_std;
  inv_std.array() = (Z.array().square().colwise().sum() * inv_w + eps).rsqrt();
  Z.array().rowwise() *= inv_std.array();
}

// The affine part as an expression, gamma . xhat + beta, so a caller can fuse the activation.
template <class DX, class DG, class DB>
auto layer_norm_affine(const Eigen::MatrixBase<DX>& xhat, const Eigen::MatrixBase<DG>& gamma,
                       const Eigen::MatrixBase<DB>& beta) {
  return (xhat.derived().array().colwise() * gamma.derived().array()).colwise() + beta.derived().array();
}

// Y = gamma . xhat + beta after normalizing Z into xhat (Y may not alias Z).
template <class DZ, class DI, class DG, class DB, class DY>
void layer_norm_forward(const Eigen::MatrixBase<DZ>& Z, const Eigen::MatrixBase<DI>& inv_std,
                        const Eigen::MatrixBase<DG>& gamma, const Eigen::MatrixBase<DB>& beta,
                        const Eigen::MatrixBase<DY>& Y_, typename DZ::Scalar eps) {
  layer_norm_normalize(Z, inv_std, eps);
  const_cast<Eigen::MatrixBase<DY>&>(Y_).derived().array() = layer_norm_affine(Z, gamma, beta);
}

// dY (w x B) -> dZ (w x B, may alias dY); m1, m2: 1 x B scratch rows. Parameter gradients
// (overwritten) when g_gamma is non-null.
template <class DX, class DI, class DG, class DD, class DZo, class R1, class R2, class GG, class GB>
void layer_norm_backward(const Eigen::MatrixBase<DX>& xhat, const Eigen::MatrixBase<DI>& inv_std,
                         const Eigen::MatrixBase<DG>& gamma, const Eigen::MatrixBase<DD>& dY,
                         const Eigen::MatrixBase<DZo>& dZ_, Eigen::MatrixBase<R1>& m1, Eigen::MatrixBase<R2>& m2,
                         GG* g_gamma, GB* g_beta) {
  using S = typename DX::Scalar;
  auto& dZ = const_cast<Eigen::MatrixBase<DZo>&>(dZ_).derived();
  if (g_gamma) {  // before dZ (possibly dY itself) is overwritten
    g_gamma->noalias() = (dY.array() * xhat.array()).matrix().rowwise().sum();
    g_beta->noalias() = dY.rowwise().sum();
  }
  const S inv_w = S(1) / static_cast<S>(xhat.rows());
  // dxhat is stored first: column sums of the broadcast expression itself are not vectorized
  // (measured 10x slower). Element-wise passes, so dZ may alias dY.
  dZ.array() = dY.derived().array().colwise() * gamma.derived().array();
  m1.derived().array() = dZ.array().colwise().sum() * inv_w;
  m2.derived().array() = (dZ.array() * xhat.derived().array()).colwise().sum() * inv_w;
  // Column by column (contiguous, scalars broadcast): clang 14 did not vectorize the same pass written with three
  // row-vector broadcasts (bench_sac, float: 1,039 -> 1,474 updates/s with clang; g++ unchanged, same bits).
  for (Eigen::Index j = 0; j < dZ.cols(); ++j)
    dZ.col(j).array() =
        (dZ.col(j).array() - m1.derived()(j) - xhat.derived().col(j).array() * m2.derived()(j)) * inv_std.derived()(j);
}

}  // namespace minnorm::nn
