// The online CLF-QP: with a huge slack weight and a loose box it gives the closed-form min-norm input
// -a b' / (b b') (a > 0) or 0 (a <= 0); with a tight box every torque stays inside it and the slack takes up what
// the box refuses; on RABBIT's states it agrees with the min-norm controller of the same model. Both controllers
// meet the WalkingController concept, and a type without act(q, qdot) does not.
#include <random>

#include "check.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/rabbit/clf_qp_controller.hpp"
#include "minnorm/rabbit/controllers.hpp"

using namespace minnorm;
using namespace minnorm::rabbit;

struct NoAct {
  U step(const Q&, const Q&) { return U::Zero(); }
};
static_assert(WalkingController<ClfQpController> && WalkingController<RabbitController>);
static_assert(!WalkingController<NoAct>);

int main() {
  const Model model = default_model();
  const Gait gait = published_gait();
  ClfQpController loose(model, gait, ResClfConfig{}, 1e12, 1e6);
  Rng rng(3);
  for (int t = 0; t < 50; ++t) {
    Matrix<1, 4> b;
    fill_normal(b, rng);
    const double a = std::normal_distribution<double>(0, 10)(rng);
    const U u = loose.solve(a, b);
    const U closed = a > 0 ? U(-a * b.transpose() / b.squaredNorm()) : U::Zero();
    CHECK(loose.last_ok());
    CHECK_MATRIX_NEAR(u, closed, 1e-6 * (1 + closed.norm()));
  }
  ClfQpController tight(model, gait, ResClfConfig{}, 1e3, 5.0);
  for (int t = 0; t < 50; ++t) {
    Matrix<1, 4> b;
    fill_normal(b, rng);
    const double a = 100 + std::abs(std::normal_distribution<double>(0, 100)(rng));
    const U u = tight.solve(a, b);
    CHECK(tight.last_ok());
    CHECK(u.cwiseAbs().maxCoeff() <= 5.0 + 1e-9);
    CHECK(a + (b * u)(0) <= tight.last_delta() + 1e-6);  // the CLF row holds with the slack
    CHECK(tight.last_delta() > 0);                       // the box binds: the slack is used
  }
  // On the gait's own states: the QP (huge p, the closed form's box) against the min-norm controller.
  RabbitController mn(model, gait);
  ClfQpController qp(model, gait, ResClfConfig{}, 1e12, 1e6);
  for (int k = 0; k < 20; ++k) {
    Q q = gait.q0, v = gait.dq0;
    Q dq;
    fill_normal(dq, rng);
    q += 0.01 * dq;
    CHECK_MATRIX_NEAR(qp.act(q, v), mn.act(q, v), 1e-5 * (1 + mn.act(q, v).norm()));
  }
  return minnorm_test::report();
}
