// A dense (fully connected) layer on a batch, y = W x + b for every column x of X (features x batch),
// so forward and backward are GEMMs: Y = W X + b 1^T, dW = dY X^T, db = dY 1, dX = W^T dY.
// Free functions over Eigen expressions: the MLP keeps W and b as views into one flat parameter vector.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "minnorm/core/random.hpp"

namespace minnorm::nn {

template <class DW, class DB, class DX, class DY>
void dense_forward(const Eigen::MatrixBase<DW>& W, const Eigen::MatrixBase<DB>& b, const Eigen::MatrixBase<DX>& X,
                   const Eigen::MatrixBase<DY>& Y_) {
  auto& Y = const_cast<Eigen::MatrixBase<DY>&>(Y_).derived();  // Eigen's idiom for writable views
  Y.colwise() = b;  // the bias first, then accumulate: saves the GEMM's zero fill and a pass
  Y.noalias() += W * X;
}

// Parameter gradients of sum(dY . Y) (overwritten, not accumulated).
template <class DX, class DG, class GW, class GB>
void dense_backward_params(const Eigen::MatrixBase<DX>& X, const Eigen::MatrixBase<DG>& dY,
                           const Eigen::MatrixBase<GW>& gW_, const Eigen::MatrixBase<GB>& gb_) {
  auto& gW = const_cast<Eigen::MatrixBase<GW>&>(gW_).derived();
  auto& gb = const_cast<Eigen::MatrixBase<GB>&>(gb_).derived();
  gW.noalias() = dY * X.transpose();
  gb.noalias() = dY.rowwise().sum();
}

// Input gradient dX = W^T dY.
template <class DW, class DG, class DXo>
void dense_backward_input(const Eigen::MatrixBase<DW>& W, const Eigen::MatrixBase<DG>& dY,
                          const Eigen::MatrixBase<DXo>& dX_) {
  auto& dX = const_cast<Eigen::MatrixBase<DXo>&>(dX_).derived();
  dX.noalias() = W.transpose() * dY;
}

// PyTorch's nn.Linear default: W and b ~ U(-k, k), k = 1 / sqrt(fan_in); `scale` shrinks both
// (a small output layer makes a policy start near zero).
template <class DW, class DB>
void dense_init(const Eigen::MatrixBase<DW>& W_, const Eigen::MatrixBase<DB>& b_, Rng& rng, double scale = 1.0) {
  auto& W = const_cast<Eigen::MatrixBase<DW>&>(W_).derived();
  auto& b = const_cast<Eigen::MatrixBase<DB>&>(b_).derived();
  using S = typename DW::Scalar;
  const double k = scale / std::sqrt(static_cast<double>(W.cols()));
  for (Eigen::Index j = 0; j < W.cols(); ++j)
    for (Eigen::Index i = 0; i < W.rows(); ++i) W(i, j) = static_cast<S>(uniform(rng, -k, k));
  for (Eigen::Index i = 0; i < b.size(); ++i) b(i) = static_cast<S>(uniform(rng, -k, k));
}

}  // namespace minnorm::nn
