// Gait: Bezier endpoints are the first and last coefficients; first and second derivatives against
// finite differences (also outside [0, 1], tau is not clamped); phase of the published states
// (tau 0.049 after impact, about 1.04 before); the gait file in models/ equals the published gait.
#include "minnorm/rabbit/gait.hpp"
#include "check.hpp"
#include "minnorm/rabbit/gait_file.hpp"

using namespace minnorm::rabbit;

int main() {
  const Gait g = published_gait();
  CHECK_MATRIX_NEAR(bezier(g.alpha, 0.0).y, g.alpha.col(0), 1e-15);
  CHECK_MATRIX_NEAR(bezier(g.alpha, 1.0).y, g.alpha.col(5), 1e-15);
  CHECK_MATRIX_NEAR(bezier(g.alpha, 0.0).dy, (5.0 * (g.alpha.col(1) - g.alpha.col(0))).eval(), 1e-13);
  const double h = 1e-5;
  for (double tau : {-0.1, 0.0, 0.2, 0.5, 0.77, 1.0, 1.04}) {
    const BezierEval b = bezier(g.alpha, tau);
    const Eigen::Vector4d dy_fd = (bezier(g.alpha, tau + h).y - bezier(g.alpha, tau - h).y) / (2 * h);
    const Eigen::Vector4d ddy_fd = (bezier(g.alpha, tau + h).dy - bezier(g.alpha, tau - h).dy) / (2 * h);
    CHECK_MATRIX_NEAR(b.dy, dy_fd, 1e-7);
    CHECK_MATRIX_NEAR(b.ddy, ddy_fd, 1e-6);
  }
  // A constant Bezier is constant; a linear one (alpha_k = k/5) is tau.
  Alpha lin;
  for (int k = 0; k < 6; ++k) lin.col(k).setConstant(k / 5.0);
  CHECK_NEAR(bezier(lin, 0.3).y(2), 0.3, 1e-15);
  CHECK_NEAR(bezier(lin, 0.3).dy(1), 1.0, 1e-14);
  CHECK_NEAR(bezier(lin, 0.3).ddy(0), 0.0, 1e-13);
  // Phase on the published orbit: tau runs 0.049 to 1.039 (it is not clamped).
  CHECK_NEAR(phase_tau(g, g.q0), 0.049, 1e-3);
  CHECK_NEAR(phase_tau(g, g.q_minus), 1.039, 2e-3);
  CHECK_NEAR(phase_theta(g.q0), g.q0(2) + g.q0(3) + 0.5 * g.q0(4), 1e-15);
  // The model file holds the same gait.
  const Gait f = read_gait_file(std::string(MINNORM_MODELS_DIR) + "/rabbit_gait.txt");
  CHECK_MATRIX_NEAR(f.alpha, g.alpha, 0.0);
  CHECK_MATRIX_NEAR(f.q0, g.q0, 0.0);
  CHECK_MATRIX_NEAR(f.dq0, g.dq0, 0.0);
  CHECK_MATRIX_NEAR(f.q_minus, g.q_minus, 0.0);
  CHECK_MATRIX_NEAR(f.dq_minus, g.dq_minus, 0.0);
  CHECK_NEAR(f.theta_minus, g.theta_minus, 0.0);
  CHECK_NEAR(f.theta_plus, g.theta_plus, 0.0);
  return minnorm_test::report();
}
