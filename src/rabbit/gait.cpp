// The published RABBIT gait, its phase variable and the degree-5 Bezier virtual constraints
// (minnorm/rabbit/gait.hpp).
#include "minnorm/rabbit/gait.hpp"

namespace minnorm::rabbit {

Gait published_gait() {
  Gait g;
  g.alpha << 2.42225522164138, 2.50944978892455, 2.66152682946601, 2.78780950883388, 2.88091497548752,
      2.94002391033518,  //
      0.667715484387163, 0.638300798629787, 0.490574595122909, 0.478548440963253, 0.473893838339675,
      0.576633115386526,  //
      2.94201463482336, 2.99945422582175, 2.85290119992043, 2.52843337205465, 2.42762552077273,
      2.44116379159792,  //
      0.575072495911993, 0.635317622337650, 1.13813693839107, 1.22909640103678, 1.00446628056820, 0.717766128548961;
  g.theta_minus = 2.903323878938605;
  g.theta_plus = 3.384545423940834;
  g.q0 << -0.161463255651884, 0.739782734886561, 0.152681626367748, 2.44507104015569, 0.658106151373543,
      2.95111227794945, 0.599243461678844;
  g.dq0 << 0.781190436522269, 0.243063912942872, 0.247793330530586, 1.10287289727466, -0.548512132037030,
      0.203061891957879, 1.50818729243256;
  g.q_minus << 0.199451, 0.739646, 0.152582, 2.951212, 0.599143, 2.444971, 0.658206;
  g.dq_minus << 1.029290, -0.500149, -0.270855, 0.818122, 1.840532, 0.467767, -4.476488;
  return g;
}

Q phase_row() {
  Q c = Q::Zero();
  c(kTorso) = 1.0;
  c(kQ1R) = 1.0;
  c(kQ2R) = 0.5;
  return c;
}
double phase_theta(const Q& q) { return phase_row().dot(q); }
double phase_tau(const Gait& g, const Q& q) {
  return (phase_theta(q) - g.theta_minus) / (g.theta_plus - g.theta_minus);
}
double phase_tau_dot(const Gait& g, const Q& qdot) { return phase_row().dot(qdot) / (g.theta_plus - g.theta_minus); }

BezierEval bezier(const Alpha& alpha, double tau) {
  constexpr double binom5[6] = {1, 5, 10, 10, 5, 1};
  constexpr double binom4[5] = {1, 4, 6, 4, 1};
  constexpr double binom3[4] = {1, 3, 3, 1};
  const double s = 1.0 - tau;
  double tp[6], sp[6];
  tp[0] = sp[0] = 1.0;
  for (int k = 1; k < 6; ++k) {
    tp[k] = tp[k - 1] * tau;
    sp[k] = sp[k - 1] * s;
  }
  BezierEval b{Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};
  for (int k = 0; k <= 5; ++k) b.y += alpha.col(k) * (binom5[k] * tp[k] * sp[5 - k]);
  // Derivative of a Bezier: degree 4 on the differences 5 (alpha_{k+1} - alpha_k).
  for (int k = 0; k <= 4; ++k) b.dy += 5.0 * (alpha.col(k + 1) - alpha.col(k)) * (binom4[k] * tp[k] * sp[4 - k]);
  for (int k = 0; k <= 3; ++k)
    b.ddy += 20.0 * (alpha.col(k + 2) - 2.0 * alpha.col(k + 1) + alpha.col(k)) * (binom3[k] * tp[k] * sp[3 - k]);
  return b;
}

}  // namespace minnorm::rabbit
