// Layer normalization (Ba, Kiros, Hinton 2016) over the features of each column (sample):
// xhat = (z - mean(z)) / sqrt(var(z) + eps), y = gamma . xhat + beta (biased variance, as PyTorch).
// Backward: dxhat = gamma . dy, dz = inv_std (dxhat - mean(dxhat) - xhat mean(dxhat . xhat)).
#pragma once

#include <Eigen/Core>

namespace minnorm::nn {

// Z (w x B) is normalized in place into xhat; inv_std (1 x B) is stored for the backward pass;
// Y = gamma . xhat + beta (may not alias Z).
template <class DZ, class DI, class DG, class DB, class DY>
void layer_norm_forward(const Eigen::MatrixBase<DZ>& Z_, const Eigen::MatrixBase<DI>& inv_std_,
                        const Eigen::MatrixBase<DG>& gamma, const Eigen::MatrixBase<DB>& beta,
                        const Eigen::MatrixBase<DY>& Y_, typename DZ::Scalar eps) {
  using S = typename DZ::Scalar;
  auto& Z = const_cast<Eigen::MatrixBase<DZ>&>(Z_).derived();
  auto& inv_std = const_cast<Eigen::MatrixBase<DI>&>(inv_std_).derived();
  auto& Y = const_cast<Eigen::MatrixBase<DY>&>(Y_).derived();
  const S inv_w = S(1) / static_cast<S>(Z.rows());
  for (Eigen::Index j = 0; j < Z.cols(); ++j) {
    auto z = Z.col(j).array();
    const S mean = z.sum() * inv_w;
    z -= mean;
    const S is = S(1) / std::sqrt(z.square().sum() * inv_w + eps);
    inv_std(0, j) = is;
    z *= is;
    Y.col(j).array() = gamma.array() * z + beta.array();
  }
}

// dY (w x B) -> dZ (w x B, may alias dY). Parameter gradients (overwritten) when g_gamma is non-null.
template <class DX, class DI, class DG, class DD, class DZo, class GG, class GB>
void layer_norm_backward(const Eigen::MatrixBase<DX>& xhat, const Eigen::MatrixBase<DI>& inv_std,
                         const Eigen::MatrixBase<DG>& gamma, const Eigen::MatrixBase<DD>& dY,
                         const Eigen::MatrixBase<DZo>& dZ_, GG* g_gamma, GB* g_beta) {
  using S = typename DX::Scalar;
  auto& dZ = const_cast<Eigen::MatrixBase<DZo>&>(dZ_).derived();
  if (g_gamma) {
    g_gamma->noalias() = (dY.array() * xhat.array()).matrix().rowwise().sum();
    g_beta->noalias() = dY.rowwise().sum();
  }
  const S inv_w = S(1) / static_cast<S>(xhat.rows());
  for (Eigen::Index j = 0; j < xhat.cols(); ++j) {
    // Per column so no temporaries are needed; the GEMMs dominate the cost anyway.
    const auto x = xhat.col(j).array();
    const auto dxhat = gamma.array() * dY.col(j).array();
    const S m1 = dxhat.sum() * inv_w;
    const S m2 = (dxhat * x).sum() * inv_w;
    dZ.col(j).array() = inv_std(0, j) * (dxhat - m1 - x * m2);
  }
}

}  // namespace minnorm::nn
