// Hybrid-zero-dynamics outputs of RABBIT in single support (Westervelt et al. 2007, ch. 5; Ames et al.,
// IEEE TAC 2014): y = H0 q - y_d(tau(q)), ydot = (dy/dq) qdot, and from the stance-constrained dynamics
// qddot = a0 + A1 u: yddot = L_f^2 y + L_g L_f y u, with
// L_f^2 y = (dy/dq) a0 - y_d''(tau) taudot^2 and L_g L_f y = (dy/dq) A1.
#pragma once

#include <Eigen/Core>

#include "minnorm/rabbit/gait.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"

namespace minnorm::rabbit {

using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;
using Eta = Eigen::Matrix<double, 8, 1>;  // eta = (y, ydot)

// y and ydot only (no dynamics): cheap, for logging and for the CLF value.
struct Outputs {
  Vec4 y, ydot;
  double tau = 0.0, tau_dot = 0.0;
  Eta eta() const {
    Eta e;
    e.head<4>() = y;
    e.tail<4>() = ydot;
    return e;
  }
};

Outputs outputs(const Gait& g, const Q& q, const Q& qdot);

// dy/dq = H0 - y_d'(tau) c^T / (theta_plus - theta_minus), a 4x7 matrix.
Eigen::Matrix<double, 4, 7> output_jacobian(const Gait& g, const Q& q);

// Everything a CLF controller needs at (q, qdot), from a model of any mass scale.
struct HzdTerms : Outputs {
  Vec4 lf2y;            // L_f^2 y
  Mat4 lglfy;           // L_g L_f y (decoupling matrix)
  StanceAffine stance;  // qddot and the stance force, affine in u
};

HzdTerms hzd_terms(const Model& m, const Gait& g, const Q& q, const Q& qdot);

}  // namespace minnorm::rabbit
