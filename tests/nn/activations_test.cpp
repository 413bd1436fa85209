// Activations: values (our double tanh against std::tanh, saturation) and backward by finite differences.
#include "minnorm/nn/activations.hpp"
#include "check.hpp"
#include "minnorm/core/random.hpp"
#include "nn/fd.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXd;
using minnorm::nn::Activation;

int main() {
  MatrixXd Z(4, 3);
  minnorm::Rng rng(1);
  minnorm::fill_normal(Z, rng, 2.0);
  Z(0, 0) = 800, Z(1, 0) = -800, Z(2, 0) = 1e-9;  // exp overflow / underflow, tiny
  MatrixXd H = Z;
  minnorm::nn::activation_forward(Activation::tanh, H);
  CHECK_MATRIX_NEAR(H, Z.array().tanh().matrix(), 1e-15);
  CHECK(H(0, 0) == 1.0 && H(1, 0) == -1.0);
  Eigen::MatrixXf Zf = Z.cast<float>(), Hf = Zf;
  minnorm::nn::activation_forward(Activation::tanh, Hf);
  CHECK_MATRIX_NEAR(Hf.cast<double>(), Z.array().tanh().matrix(), 1e-6);
  Z(0, 0) = 0.3, Z(1, 0) = -0.7, Z(2, 0) = 0.5;  // away from the relu kink

  for (Activation a : {Activation::tanh, Activation::relu, Activation::identity}) {
    MatrixXd R(4, 3);
    minnorm::fill_normal(R, rng);
    auto loss = [&](const VectorXd& z) {
      MatrixXd h = z.reshaped(4, 3);
      minnorm::nn::activation_forward(a, h);
      return (R.array() * h.array()).sum();
    };
    MatrixXd h = Z, dz(4, 3);
    minnorm::nn::activation_forward(a, h);
    minnorm::nn::activation_backward(a, h, R, dz);
    const VectorXd fd = minnorm_test::fd_gradient(loss, Z.reshaped());
    CHECK_MSG((VectorXd(dz.reshaped()) - fd).cwiseAbs().maxCoeff() <= minnorm_test::fd_tolerance(fd),
              minnorm::nn::activation_name(a));
  }
  CHECK(minnorm::nn::parse_activation("relu") == Activation::relu);
  CHECK_THROWS(minnorm::nn::parse_activation("sigmoid"));
  return minnorm_test::report();
}
