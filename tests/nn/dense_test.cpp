// Dense layer: forward is W X + b; every backward output matches finite differences.
#include "minnorm/nn/dense.hpp"
#include "check.hpp"
#include "nn/fd.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXd;

int main() {
  minnorm::Rng rng(3);
  const int in = 5, out = 3, B = 4;
  MatrixXd W(out, in), X(in, B), R(out, B), Y(out, B);
  VectorXd b(out);
  minnorm::nn::dense_init(W, b, rng);
  minnorm::fill_normal(X, rng);
  minnorm::fill_normal(R, rng);
  CHECK(W.cwiseAbs().maxCoeff() <= 1 / std::sqrt(5.0));
  minnorm::nn::dense_forward(W, b, X, Y);
  CHECK_MATRIX_NEAR(Y, (W * X).colwise() + b, 1e-12);

  // Loss sum(R . Y): analytic gradients vs finite differences in W, b and X.
  MatrixXd gW(out, in), dX(in, B);
  VectorXd gb(out);
  minnorm::nn::dense_backward_params(X, R, gW, gb);
  minnorm::nn::dense_backward_input(W, R, dX);
  auto loss = [&](const MatrixXd& W_, const VectorXd& b_, const MatrixXd& X_) {
    MatrixXd Y_(out, B);
    minnorm::nn::dense_forward(W_, b_, X_, Y_);
    return (R.array() * Y_.array()).sum();
  };
  const VectorXd fw = minnorm_test::fd_gradient(
      [&](const VectorXd& w) { return loss(MatrixXd(w.reshaped(out, in)), b, X); }, W.reshaped());
  const VectorXd fb = minnorm_test::fd_gradient([&](const VectorXd& v) { return loss(W, v, X); }, b);
  const VectorXd fx = minnorm_test::fd_gradient(
      [&](const VectorXd& x) { return loss(W, b, MatrixXd(x.reshaped(in, B))); }, X.reshaped());
  CHECK_MATRIX_NEAR(VectorXd(gW.reshaped()), fw, minnorm_test::fd_tolerance(fw));
  CHECK_MATRIX_NEAR(gb, fb, minnorm_test::fd_tolerance(fb));
  CHECK_MATRIX_NEAR(VectorXd(dX.reshaped()), fx, minnorm_test::fd_tolerance(fx));

  // The same seed gives the same weights; a different one does not.
  MatrixXd W2(out, in);
  VectorXd b2(out);
  minnorm::Rng r1(9), r2(9), r3(10);
  minnorm::nn::dense_init(W, b, r1);
  minnorm::nn::dense_init(W2, b2, r2);
  CHECK(W == W2 && b == b2);
  minnorm::nn::dense_init(W2, b2, r3);
  CHECK(W != W2);
  return minnorm_test::report();
}
