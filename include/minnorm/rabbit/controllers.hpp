// The three model-based RES-CLF controllers of RABBIT (FACTS 2), each built on a model of any mass
// scale (nominal x1, true model x2): (a) min-norm over u, the paper's u_m: a = L_f V + (c3/eps) V,
// b = L_g V, u = argmin ||u||^2 s.t. a + b u <= 0 (box-bounded: exact solver of control/min_norm.hpp);
// (b) min-norm over mu = yddot, then u = (L_g L_f y)^-1 (mu - L_f^2 y); (c) feedback linearization
// plus PD, u = (L_g L_f y)^-1 (-L_f^2 y - (Kp/eps^2) y - (Kd/eps) ydot). Laws (b), (c) clip to the box.
#pragma once

#include <Eigen/LU>
#include <limits>
#include <string>

#include "minnorm/clf/res_clf.hpp"
#include "minnorm/control/min_norm.hpp"
#include "minnorm/rabbit/hzd.hpp"

namespace minnorm::rabbit {

enum class Law { min_norm_u, min_norm_yddot, pd };

inline Law parse_law(const std::string& s) {
  if (s == "min-norm") return Law::min_norm_u;
  if (s == "min-norm-yddot") return Law::min_norm_yddot;
  if (s == "pd") return Law::pd;
  MINNORM_REQUIRE(false, "unknown law '", s, "' (expected min-norm, min-norm-yddot or pd)");
  return Law::min_norm_u;
}
inline const char* law_name(Law l) {
  return l == Law::min_norm_u ? "min-norm" : l == Law::min_norm_yddot ? "min-norm-yddot" : "pd";
}

struct ControllerConfig {
  Law law = Law::min_norm_u;
  double torque_limit = std::numeric_limits<double>::infinity();  // per joint, N m; inf: closed form
  ResClfConfig clf{};
};

// What one evaluation saw (all from the controller's own model).
struct ControlOutput {
  U u = U::Zero();
  Eta eta = Eta::Zero();
  double tau = 0.0;
  double V = 0.0, rate = 0.0;  // V and the required decrease (c3/eps) V
  double lf_v = 0.0;           // L_f V
  Eigen::Matrix<double, 1, 4> lg_v = Eigen::Matrix<double, 1, 4>::Zero();
  double a = 0.0;              // L_f V + rate: the constraint is a + L_g V u <= 0
  double multiplier = 0.0;     // of the CLF constraint (law a); 0 for the others
  bool feasible = true;        // the CLF constraint holds at u (model's prediction)
  Vec2 stance_force = Vec2::Zero();  // predicted ground force on the stance toe at u
};

class RabbitController {
 public:
  RabbitController(const Model& model, const Gait& gait, const ControllerConfig& config = {})
      : model_(model), gait_(gait), config_(config), clf_(config.clf) {
    MINNORM_REQUIRE(config.torque_limit > 0.0, "RabbitController: torque_limit is ", config.torque_limit,
                    ", expected > 0");
  }

  const Model& model() const { return model_; }
  const Gait& gait() const { return gait_; }
  const ControllerConfig& config() const { return config_; }
  const ResClf<4>& clf() const { return clf_; }

  U act(const Q& q, const Q& qdot) const { return evaluate(q, qdot).u; }

  // V(eta(q, qdot)) and the required decrease (c3/eps) V, without the dynamics (for Delta~ from data).
  double clf_value(const Q& q, const Q& qdot) const { return clf_.value(outputs(gait_, q, qdot).eta()); }
  double clf_rate(const Q& q, const Q& qdot) const { return clf_.rate(outputs(gait_, q, qdot).eta()); }

  ControlOutput evaluate(const Q& q, const Q& qdot) const {
    const HzdTerms t = hzd_terms(model_, gait_, q, qdot);
    ControlOutput out;
    out.eta = t.eta();
    out.tau = t.tau;
    out.V = clf_.value(out.eta);
    out.rate = clf_.rate(out.eta);
    const auto lie = clf_.lie_u<4>(out.eta, t.lf2y, t.lglfy);
    out.lf_v = lie.lf_v;
    out.lg_v = lie.lg_v;
    out.a = lie.lf_v + out.rate;
    const bool bounded = std::isfinite(config_.torque_limit);
    const U hi = U::Constant(config_.torque_limit), lo = -hi;
    switch (config_.law) {
      case Law::min_norm_u: {
        const MinNormResult<4> r =
            bounded ? min_norm_bounded<4>(out.a, out.lg_v, lo, hi) : min_norm_solve<4>(out.a, out.lg_v);
        out.u = r.u;
        out.multiplier = r.multiplier;
        break;
      }
      case Law::min_norm_yddot: {
        const auto l = clf_.lie_mu(out.eta);
        const Vec4 mu = min_norm_solve<4>(l.lf_v + out.rate, l.lg_v).u;
        out.u = t.lglfy.partialPivLu().solve(mu - t.lf2y);
        break;
      }
      case Law::pd: {
        const double eps = config_.clf.eps;
        const Vec4 mu = -(config_.clf.kp / (eps * eps)) * t.y - (config_.clf.kd / eps) * t.ydot;
        out.u = t.lglfy.partialPivLu().solve(mu - t.lf2y);
        break;
      }
    }
    if (bounded && config_.law != Law::min_norm_u) out.u = out.u.cwiseMax(lo).cwiseMin(hi);
    MINNORM_CHECK_FINITE(out.u, "RabbitController (", law_name(config_.law), "): u at tau = ", t.tau);
    out.feasible = out.a + out.lg_v.dot(out.u.transpose()) <= 1e-9 * (1.0 + std::abs(out.a));
    out.stance_force = t.stance.force0 + t.stance.force_u * out.u;
    return out;
  }

 private:
  Model model_;
  Gait gait_;
  ControllerConfig config_;
  ResClf<4> clf_;
};

}  // namespace minnorm::rabbit
