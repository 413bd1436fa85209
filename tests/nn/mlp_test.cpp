// MLP: shapes, seeded init, and the backward pass (parameters and input) against finite differences,
// with and without LayerNorm, tanh and relu; float agrees with double.
#include "minnorm/nn/mlp.hpp"
#include "check.hpp"
#include "nn/fd.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXd;
using namespace minnorm::nn;

static void check_gradients(const MlpConfig& cfg, const char* what) {
  Mlp<double> net(cfg);
  minnorm::Rng rng(11);
  net.init(rng);
  // Perturb the LayerNorm gains and biases so their gradients are tested away from 1 and 0.
  net.params().array() += 0.1 * VectorXd::Random(net.num_params()).array();
  const int B = 5;
  MatrixXd X(net.input_dim(), B), R(net.output_dim(), B);
  minnorm::fill_normal(X, rng);
  minnorm::fill_normal(R, rng);
  MlpWorkspace<double> ws;
  net.forward(X, ws);
  VectorXd grad(net.num_params());
  net.backward(X, R, ws, &grad, true);
  const MatrixXd dx = ws.dx;
  auto loss_p = [&](const VectorXd& p) {
    Mlp<double> n2 = net;
    n2.params() = p;
    MlpWorkspace<double> w2;
    return (R.array() * n2.forward(X, w2).array()).sum();
  };
  auto loss_x = [&](const VectorXd& x) {
    MlpWorkspace<double> w2;
    return (R.array() * net.forward(MatrixXd(x.reshaped(net.input_dim(), B)), w2).array()).sum();
  };
  const VectorXd fp = minnorm_test::fd_gradient(loss_p, net.params());
  const VectorXd fx = minnorm_test::fd_gradient(loss_x, X.reshaped());
  CHECK_MSG((grad - fp).cwiseAbs().maxCoeff() <= minnorm_test::fd_tolerance(fp),
            what << ": param grad err " << (grad - fp).cwiseAbs().maxCoeff());
  CHECK_MSG((VectorXd(dx.reshaped()) - fx).cwiseAbs().maxCoeff() <= minnorm_test::fd_tolerance(fx),
            what << ": input grad err " << (VectorXd(dx.reshaped()) - fx).cwiseAbs().maxCoeff());
  // Without parameter gradients the input gradient is the same.
  net.backward(X, R, ws, nullptr, true);
  CHECK_MATRIX_NEAR(ws.dx, dx, 1e-12);
}

int main() {
  MlpConfig rabbit{{14, 64, 64, 8}, Activation::tanh, true};
  Mlp<double> net(rabbit);
  CHECK(net.num_params() == 14 * 64 + 64 + 2 * 64 + 64 * 64 + 64 + 2 * 64 + 64 * 8 + 8);
  CHECK(net.num_layers() == 3 && net.has_ln(0) && net.has_ln(1) && !net.has_ln(2));
  CHECK_THROWS(Mlp<double>(MlpConfig{{3}}));
  CHECK_THROWS(Mlp<double>(MlpConfig{{3, 0, 2}}));

  check_gradients({{3, 7, 5, 2}, Activation::tanh, true}, "tanh+LN");
  check_gradients({{3, 7, 5, 2}, Activation::tanh, false}, "tanh");
  check_gradients({{4, 6, 3}, Activation::relu, true}, "relu+LN");
  check_gradients({{4, 2}, Activation::tanh, true}, "linear");

  // Seeded: same seed, same parameters.
  Mlp<double> a(rabbit), b(rabbit);
  minnorm::Rng r1(4), r2(4);
  a.init(r1), b.init(r2);
  CHECK(a.params() == b.params());
  // output_scale shrinks the last layer only.
  MlpConfig small = rabbit;
  small.output_scale = 1e-3;
  Mlp<double> c(small);
  minnorm::Rng r3(4);
  c.init(r3);
  CHECK(c.W(2).cwiseAbs().maxCoeff() <= 1e-3 / 8.0 + 1e-12);
  CHECK(c.W(0) == a.W(0));

  // Float forward agrees with double.
  Mlp<float> f(rabbit);
  f.params() = a.params().cast<float>();
  MatrixXd X(14, 7);
  minnorm::fill_normal(X, r1);
  MlpWorkspace<double> wd;
  MlpWorkspace<float> wf;
  const MatrixXd yd = a.forward(X, wd);
  const Eigen::MatrixXf yf = f.forward(X.cast<float>(), wf);
  CHECK_MATRIX_NEAR(yf.cast<double>(), yd, 1e-4);
  CHECK_THROWS(a.forward(MatrixXd(13, 2), wd));
  // One workspace reused by two networks of the same depth and batch but other widths (a thread's workspace
  // serving two controllers) gives what a fresh workspace gives.
  {
    MlpConfig narrow, wide;
    narrow.widths = {3, 4, 2}, wide.widths = {5, 9, 2};
    narrow.layer_norm = wide.layer_norm = true;
    Mlp<double> n(narrow), w(wide);
    minnorm::Rng r(5);
    n.init(r), w.init(r);
    MlpWorkspace<double> shared, fresh_n, fresh_w;
    const MatrixXd xn = MatrixXd::Ones(3, 1), xw = MatrixXd::Ones(5, 1);
    const MatrixXd yn = n.forward(xn, shared);
    const MatrixXd yw = w.forward(xw, shared);
    CHECK_MATRIX_NEAR(yn, n.forward(xn, fresh_n), 0.0);
    CHECK_MATRIX_NEAR(yw, w.forward(xw, fresh_w), 0.0);
    CHECK_MATRIX_NEAR(n.forward(xn, shared), yn, 0.0);
  }
  return minnorm_test::report();
}
