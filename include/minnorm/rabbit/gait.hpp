// The periodic walking gait as virtual constraints (Westervelt et al. 2007, ch. 6):
// phase theta = theta_T + q1R + q2R / 2, tau = (theta - theta_minus) / (theta_plus - theta_minus)
// (not clamped), desired outputs y_d,i(tau) = sum_k alpha_ik C(5,k) tau^k (1 - tau)^(5-k) for
// [q1R, q2R, q1L, q2L]; Bezier of degree 5 with first and second derivatives in tau.
#pragma once

#include <Eigen/Core>

#include "minnorm/rabbit/model.hpp"

namespace minnorm::rabbit {

using Alpha = Eigen::Matrix<double, 4, 6>;

struct Gait {
  Alpha alpha;
  double theta_minus = 0.0, theta_plus = 0.0;  // theta at tau = 0 and tau = 1
  Q q0, dq0;                                   // post-impact state (start of a step)
  Q q_minus, dq_minus;                         // pre-impact state (end of a step)
};

// The public gait exported by FROST (the RABBIT example of the CBF-CLF-Helper MATLAB toolbox), also in
// models/rabbit_gait.txt.
Gait published_gait();

// Phase variable and its rate: theta = c q with c = [0 0 1 1 1/2 0 0].
Q phase_row();
double phase_theta(const Q& q);
double phase_tau(const Gait& g, const Q& q);
double phase_tau_dot(const Gait& g, const Q& qdot);

// Bezier polynomial of degree 5 and its derivatives in tau (valid for any real tau).
struct BezierEval {
  Eigen::Vector4d y, dy, ddy;  // y_d, d y_d / d tau, d^2 y_d / d tau^2
};
BezierEval bezier(const Alpha& alpha, double tau);

}  // namespace minnorm::rabbit
