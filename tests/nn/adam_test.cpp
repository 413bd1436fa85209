// Adam: one step matches the PyTorch formula by hand; it minimizes a badly scaled quadratic.
#include "minnorm/nn/adam.hpp"
#include "check.hpp"

using Eigen::VectorXd;

int main() {
  minnorm::nn::Adam<double> opt(2, {0.1, 0.9, 0.999, 1e-8});
  VectorXd x(2), g(2);
  x << 1.0, -2.0;
  g << 0.5, -4.0;
  opt.step(x, g);
  // First step: m = 0.1 g, v = 0.001 g^2, mhat = g, vhat = g^2, step = lr g / (|g| + eps) = lr sign(g).
  CHECK_NEAR(x(0), 1.0 - 0.1 * 0.5 / (0.5 + 1e-8), 1e-12);
  CHECK_NEAR(x(1), -2.0 + 0.1 * 4.0 / (4.0 + 1e-8), 1e-12);
  CHECK(opt.t() == 1);
  CHECK_NEAR(opt.m()(1), -0.4, 1e-12);
  CHECK_NEAR(opt.v()(1), 0.016, 1e-12);
  opt.step(x, g);
  // Second step by hand.
  const double m = 0.9 * 0.05 + 0.1 * 0.5, v = 0.999 * 0.00025 + 0.001 * 0.25;
  const double x0 = 1.0 - 0.1 * 0.5 / (0.5 + 1e-8) - 0.1 / (1 - 0.81) * m / (std::sqrt(v / (1 - 0.999 * 0.999)) + 1e-8);
  CHECK_NEAR(x(0), x0, 1e-12);

  // f = 0.5 (100 a^2 + b^2): Adam reaches the minimum whatever the scaling.
  minnorm::nn::Adam<float> o2(2, {0.01});
  Eigen::VectorXf y(2), gy(2);
  y << 1.0f, 1.0f;
  for (int i = 0; i < 3000; ++i) {
    gy << 100 * y(0), y(1);
    o2.step(y, gy);
  }
  CHECK(y.cwiseAbs().maxCoeff() < 1e-2);
  CHECK_THROWS(minnorm::nn::Adam<double>(2, {-1.0}));
  VectorXd short_x(1);
  CHECK_THROWS(opt.step(short_x, g));
  return minnorm_test::report();
}
