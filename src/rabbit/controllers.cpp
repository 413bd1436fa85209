// The three model-based RES-CLF controllers of RABBIT (minnorm/rabbit/controllers.hpp).
#include "minnorm/rabbit/controllers.hpp"

#include <Eigen/LU>
#include <cmath>

#include "minnorm/control/min_norm.hpp"

namespace minnorm::rabbit {

Law parse_law(const std::string& s) {
  if (s == "min-norm") return Law::min_norm_u;
  if (s == "min-norm-yddot") return Law::min_norm_yddot;
  if (s == "pd") return Law::pd;
  MINNORM_REQUIRE(false, "unknown law '", s, "' (expected min-norm, min-norm-yddot or pd)");
  return Law::min_norm_u;
}
const char* law_name(Law l) {
  return l == Law::min_norm_u ? "min-norm" : l == Law::min_norm_yddot ? "min-norm-yddot" : "pd";
}

RabbitController::RabbitController(const Model& model, const Gait& gait, const ControllerConfig& config)
    : model_(model), gait_(gait), config_(config), clf_(config.clf) {
  MINNORM_REQUIRE(config.torque_limit > 0.0, "RabbitController: torque_limit is ", config.torque_limit,
                  ", expected > 0");
}

double RabbitController::clf_value(const Q& q, const Q& qdot) const {
  return clf_.value(outputs(gait_, q, qdot).eta());
}
double RabbitController::clf_rate(const Q& q, const Q& qdot) const { return clf_.rate(outputs(gait_, q, qdot).eta()); }

ControlOutput RabbitController::evaluate(const Q& q, const Q& qdot) const {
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

}  // namespace minnorm::rabbit
