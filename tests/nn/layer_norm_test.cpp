// LayerNorm: each column has mean beta and (biased) std gamma; backward matches finite differences.
#include "minnorm/nn/layer_norm.hpp"
#include "check.hpp"
#include "minnorm/core/random.hpp"
#include "nn/fd.hpp"

using Eigen::MatrixXd;
using Eigen::RowVectorXd;
using Eigen::VectorXd;

int main() {
  const int w = 6, B = 3;
  minnorm::Rng rng(5);
  MatrixXd Z(w, B), R(w, B);
  VectorXd gamma(w), beta(w);
  minnorm::fill_normal(Z, rng, 3.0);
  minnorm::fill_normal(R, rng);
  minnorm::fill_normal(gamma, rng);
  minnorm::fill_normal(beta, rng);
  auto forward = [&](MatrixXd z, const VectorXd& g, const VectorXd& b, MatrixXd* xhat = nullptr,
                     RowVectorXd* is = nullptr) {
    MatrixXd y(w, B);
    RowVectorXd inv(B);
    minnorm::nn::layer_norm_forward(z, inv, g, b, y, 1e-5);
    if (xhat) *xhat = z, *is = inv;
    return y;
  };
  {
    VectorXd ones = VectorXd::Ones(w), zeros = VectorXd::Zero(w);
    const MatrixXd y = forward(Z, ones, zeros);
    CHECK_MATRIX_NEAR(y.colwise().mean(), RowVectorXd::Zero(B), 1e-12);
    CHECK_MATRIX_NEAR(y.array().square().colwise().mean().matrix(), RowVectorXd::Ones(B), 1e-5);
  }
  MatrixXd xhat, dZ(w, B);
  RowVectorXd inv;
  forward(Z, gamma, beta, &xhat, &inv);
  VectorXd gg(w), gb(w);
  RowVectorXd m1(B), m2(B);
  minnorm::nn::layer_norm_backward(xhat, inv, gamma, R, dZ, m1, m2, &gg, &gb);
  auto loss = [&](const MatrixXd& z, const VectorXd& g, const VectorXd& b) {
    return (R.array() * forward(z, g, b).array()).sum();
  };
  const VectorXd fz =
      minnorm_test::fd_gradient([&](const VectorXd& z) { return loss(z.reshaped(w, B), gamma, beta); }, Z.reshaped());
  const VectorXd fg = minnorm_test::fd_gradient([&](const VectorXd& g) { return loss(Z, g, beta); }, gamma);
  const VectorXd fb = minnorm_test::fd_gradient([&](const VectorXd& b) { return loss(Z, gamma, b); }, beta);
  CHECK_MATRIX_NEAR(VectorXd(dZ.reshaped()), fz, minnorm_test::fd_tolerance(fz));
  CHECK_MATRIX_NEAR(gg, fg, minnorm_test::fd_tolerance(fg));
  CHECK_MATRIX_NEAR(gb, fb, minnorm_test::fd_tolerance(fb));
  // In place (dZ aliasing dY) gives the same result.
  MatrixXd d2 = R;
  minnorm::nn::layer_norm_backward(xhat, inv, gamma, d2, d2, m1, m2, static_cast<VectorXd*>(nullptr),
                                   static_cast<VectorXd*>(nullptr));
  CHECK_MATRIX_NEAR(d2, dZ, 1e-14);
  return minnorm_test::report();
}
