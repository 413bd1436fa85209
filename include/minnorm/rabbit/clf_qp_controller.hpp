// The online CLF-QP controller for RABBIT (the RES-CLF of Ames et al., IEEE TAC 2014, as a QP constraint
// relaxed by a slack delta): each call solves min ||u||^2 + p delta^2 subject to
// L_f V + L_g V u + rate(eta) <= delta and the torque box |u_j| <= limit, on a model's HZD terms, with the
// dense active-set QP of control/dense_qp.hpp. What the learned controller is compared against in cost per call.
#pragma once

#include "minnorm/clf/res_clf.hpp"
#include "minnorm/control/dense_qp.hpp"
#include "minnorm/rabbit/gait.hpp"
#include "minnorm/rabbit/hzd.hpp"
#include "minnorm/rabbit/model.hpp"
#include "minnorm/rabbit/walking_controller.hpp"

namespace minnorm::rabbit {

// The online CLF-QP in z = (u, delta): H = 2 diag(1, 1, 1, 1, p), rows [L_g V, -1] z <= -a and the box.
class ClfQpController {
 public:
  ClfQpController(const Model& model, const Gait& gait, const ResClfConfig& clf, double slack_weight,
                  double torque_limit)
      : model_(model), gait_(gait), clf_(clf) {
    A_.setZero();
    A_(0, 4) = -1;
    A_.block<4, 4>(1, 0).setIdentity();
    A_.block<4, 4>(5, 0) = -Matrix<4, 4>::Identity();
    b_.setConstant(torque_limit);
    H_ = 2 * Matrix<5, 5>::Identity();
    H_(4, 4) = 2 * slack_weight;
  }

  // The full per-call cost: HZD terms of the model, V and its Lie derivatives, then the QP.
  U act(const Q& q, const Q& qdot) {
    const HzdTerms t = hzd_terms(model_, gait_, q, qdot);
    const Eta eta = t.eta();
    const auto lie = clf_.lie_u<4>(eta, t.lf2y, t.lglfy);
    return solve(lie.lf_v + clf_.rate(eta), lie.lg_v);
  }

  // The QP alone, on given a = L_f V + rate and b = L_g V (factors H each call, as a generic online solver).
  U solve(double a, const Matrix<1, 4>& lg_v) {
    A_.block<1, 4>(0, 0) = lg_v;
    b_(0) = -a;
    const auto& r = qp_.solve(H_, Vector<5>::Zero(), A_, b_);
    last_ok_ = r.ok();
    last_delta_ = r.z(4);
    return r.z.head<4>();
  }
  bool last_ok() const { return last_ok_; }
  double last_delta() const { return last_delta_; }

 private:
  Model model_;
  Gait gait_;
  ResClf<4> clf_;
  Matrix<5, 5> H_;
  Matrix<9, 5> A_;
  Vector<9> b_;
  DenseQp<5, 9> qp_;
  bool last_ok_ = true;
  double last_delta_ = 0;
};

static_assert(WalkingController<ClfQpController>);

}  // namespace minnorm::rabbit
