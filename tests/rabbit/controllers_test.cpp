// The three laws: (a) puts the CLF constraint exactly active (a + L_g V u = 0) along L_g V when
// a > 0, else u = 0; bounded (a) stays in the box and equals the closed form when the box is loose;
// (b) makes Vdot = -(c3/eps) V through yddot; (c) makes yddot the PD target; a true-model (x2)
// controller gives exactly twice the torque; L_f V, L_g V against finite differences of V along the flow.
#include "minnorm/rabbit/controllers.hpp"
#include "check.hpp"

using namespace minnorm;
using namespace minnorm::rabbit;

int main() {
  const Model m = default_model();
  const Gait g = published_gait();
  // A perturbed start so that the CLF constraint is active.
  Q q = g.q0, v = g.dq0;
  q(kQ1L) += 0.05;
  q(kQ2R) -= 0.02;
  v(kQ1L) += 1.0;
  v(kQ2L) += 0.5;
  ControllerConfig ca;
  const RabbitController a(m, g, ca);
  const ControlOutput oa = a.evaluate(q, v);
  std::cout << "law a: V " << oa.V << ", a " << oa.a << ", u " << oa.u.transpose() << "\n";
  CHECK(oa.a > 0.0);
  CHECK_NEAR(oa.a + oa.lg_v.dot(oa.u.transpose()), 0.0, 1e-9 * std::abs(oa.a));
  CHECK_NEAR(std::abs(oa.u.normalized().dot(oa.lg_v.normalized().transpose())), 1.0, 1e-12);
  CHECK(oa.feasible);
  CHECK_NEAR(a.clf_value(q, v), oa.V, 1e-12 * oa.V);
  CHECK_NEAR(a.clf_rate(q, v), oa.rate, 1e-12 * oa.rate);
  // On the constraint surface (y = ydot = 0 gives V = 0 and a = 0): u = 0.
  Q q_on = g.q0;
  for (int i = 0; i < 300; ++i) q_on.tail<4>() = bezier(g.alpha, phase_tau(g, q_on)).y;
  Q v_on = g.dq0;
  v_on.tail<4>() = bezier(g.alpha, phase_tau(g, q_on)).dy * phase_tau_dot(g, v_on);
  for (int i = 0; i < 300; ++i) v_on.tail<4>() = bezier(g.alpha, phase_tau(g, q_on)).dy * phase_tau_dot(g, v_on);
  CHECK_MATRIX_NEAR(a.act(q_on, v_on), U::Zero().eval(), 1e-6);

  // L_f V, L_g V: Vdot along the model's stance flow at u equals L_f V + L_g V u.
  {
    const double h = 1e-6;
    const U u(15.0, -7.0, 3.0, 11.0);
    const StanceAcceleration s = stance_dynamics(m, q, v, u);
    const double Vp = a.clf().value(outputs(g, q + h * v, v + h * s.qddot).eta());
    const double Vm = a.clf().value(outputs(g, q - h * v, v - h * s.qddot).eta());
    CHECK_NEAR((Vp - Vm) / (2 * h), oa.lf_v + oa.lg_v.dot(u.transpose()), 1e-5 * (1.0 + std::abs(oa.lf_v)));
  }

  // Bounded (a): inside the box; the same as the closed form when the box does not bind.
  ControllerConfig cb = ca;
  cb.torque_limit = 1e6;
  CHECK_MATRIX_NEAR(RabbitController(m, g, cb).act(q, v), oa.u, 1e-9);
  cb.torque_limit = 0.5 * oa.u.cwiseAbs().maxCoeff();
  const U ub = RabbitController(m, g, cb).act(q, v);
  CHECK(ub.cwiseAbs().maxCoeff() <= cb.torque_limit + 1e-12);

  // (b): Vdot = -rate exactly when active, through yddot.
  ControllerConfig cmu = ca;
  cmu.law = Law::min_norm_yddot;
  const ControlOutput ob = RabbitController(m, g, cmu).evaluate(q, v);
  if (ob.a + ob.lg_v.dot(U::Zero().transpose()) > 0.0) {
    CHECK_NEAR(ob.lf_v + ob.lg_v.dot(ob.u.transpose()), -ob.rate, 1e-6 * (1.0 + ob.rate));
  }
  // (c): yddot of the model equals the PD target.
  ControllerConfig cpd = ca;
  cpd.law = Law::pd;
  const U uc = RabbitController(m, g, cpd).act(q, v);
  const HzdTerms t = hzd_terms(m, g, q, v);
  const double eps = ca.clf.eps;
  const Vec4 yddot = t.lf2y + t.lglfy * uc;
  const Vec4 target = -(1.0 / (eps * eps)) * t.y - (1.8 / eps) * t.ydot;
  CHECK_MATRIX_NEAR(yddot, target, 1e-8);

  // True-model controller (x2): exactly twice the nominal torque, every law.
  for (Law law : {Law::min_norm_u, Law::min_norm_yddot, Law::pd}) {
    ControllerConfig c = ca;
    c.law = law;
    const U u1 = RabbitController(m, g, c).act(q, v);
    const U u2 = RabbitController(m.scaled(2.0), g, c).act(q, v);
    CHECK_MATRIX_NEAR(u2, (2.0 * u1).eval(), 1e-9 * (1.0 + u1.norm()));
  }
  CHECK(parse_law("pd") == Law::pd);
  CHECK(parse_law("min-norm") == Law::min_norm_u);
  CHECK_THROWS(parse_law("lqr"));
  ControllerConfig bad = ca;
  bad.torque_limit = -1.0;
  CHECK_THROWS(RabbitController(m, g, bad));
  return minnorm_test::report();
}
