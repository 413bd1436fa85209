// The three model-based RES-CLF controllers of RABBIT (Ames et al., IEEE TAC 2014), each built on a model of any mass
// scale (nominal x1, true model x2): (a) min-norm over u, the paper's u_m: a = L_f V + (c3/eps) V,
// b = L_g V, u = argmin ||u||^2 s.t. a + b u <= 0 (box-bounded: exact solver of control/min_norm.hpp);
// (b) min-norm over mu = yddot, then u = (L_g L_f y)^-1 (mu - L_f^2 y); (c) feedback linearization
// plus PD, u = (L_g L_f y)^-1 (-L_f^2 y - (Kp/eps^2) y - (Kd/eps) ydot). Laws (b), (c) clip to the box.
#pragma once

#include <limits>
#include <string>

#include "minnorm/clf/res_clf.hpp"
#include "minnorm/rabbit/hzd.hpp"
#include "minnorm/rabbit/walking_controller.hpp"

namespace minnorm::rabbit {

enum class Law { min_norm_u, min_norm_yddot, pd };

Law parse_law(const std::string& s);  // "min-norm", "min-norm-yddot" or "pd"
const char* law_name(Law l);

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
  double a = 0.0;                    // L_f V + rate: the constraint is a + L_g V u <= 0
  double multiplier = 0.0;           // of the CLF constraint (law a); 0 for the others
  bool feasible = true;              // the CLF constraint holds at u (model's prediction)
  Vec2 stance_force = Vec2::Zero();  // predicted ground force on the stance toe at u
};

class RabbitController {
 public:
  RabbitController(const Model& model, const Gait& gait, const ControllerConfig& config = {});

  const Model& model() const { return model_; }
  const Gait& gait() const { return gait_; }
  const ControllerConfig& config() const { return config_; }
  const ResClf<4>& clf() const { return clf_; }

  U act(const Q& q, const Q& qdot) const { return evaluate(q, qdot).u; }

  // V(eta(q, qdot)) and the required decrease (c3/eps) V, without the dynamics (for Delta~ from data).
  double clf_value(const Q& q, const Q& qdot) const;
  double clf_rate(const Q& q, const Q& qdot) const;

  ControlOutput evaluate(const Q& q, const Q& qdot) const;

 private:
  Model model_;
  Gait gait_;
  ControllerConfig config_;
  ResClf<4> clf_;
};
static_assert(WalkingController<RabbitController>);

}  // namespace minnorm::rabbit
