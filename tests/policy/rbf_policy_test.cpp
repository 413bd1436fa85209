// RBF policies: features times theta equals act(x, theta) (plain and structured); the residual form
// adds u_m; with theta = 0 the residual policy is the model's controller; bad theta is rejected.
#include "minnorm/policy/rbf_policy.hpp"
#include "check.hpp"
#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/policy/structured_basis.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"

using namespace minnorm;

// act(x) called below `bytes` more of stack, so its stack buffer sits at another address, as it does on another
// thread's stack.
template <class P>
[[gnu::noinline]] Vector<2> act_here(const P& policy, const Vector<4>& x) {
  return policy.act(x);
}
template <class P>
[[gnu::noinline]] Vector<2> act_shifted(const P& policy, const Vector<4>& x, int bytes) {
  volatile char* pad = static_cast<char*>(__builtin_alloca(static_cast<size_t>(bytes)));
  pad[0] = 1;
  return act_here(policy, x);
}

int main() {
  const QuadraticClf<4> clf = double_pendulum_clf();
  const EllipsoidSampler<4> region(clf.P(), clf.level());
  const MinNormController u_m(DoublePendulum::half_model(), clf);
  using Ctrl = decltype(u_m);
  const RbfPolicy<4, 2> plain(RbfBasis<4>(region, 30, 1.5, 1));
  const RbfPolicy<4, 2, MinNormStructure<std::remove_const_t<Ctrl>>> structured(RbfBasis<4>(region, 30, 1.5, 1), {u_m});
  CHECK(plain.num_params() == 60);
  CHECK(structured.num_params() == 240);
  Rng rng(4);
  for (int t = 0; t < 10; ++t) {
    const Vector<4> x = region.sample(rng);
    VectorX th(60), ts(240);
    fill_normal(th, rng), fill_normal(ts, rng);
    CHECK_MATRIX_NEAR(plain.features(x) * th, plain.act(x, th), 1e-12);
    CHECK_MATRIX_NEAR(structured.features(x) * ts, structured.act(x, ts), 1e-9);
    const ResidualPolicy res(u_m, plain);
    CHECK_MATRIX_NEAR(res.act(x, th), u_m.act(x) + plain.act(x, th), 1e-12);
    CHECK_MATRIX_NEAR(res.act(x, VectorX::Zero(60)), u_m.act(x), 0.0);
    CHECK_MATRIX_NEAR(res.offset(x) + res.features(x) * th, res.act(x, th), 1e-12);
  }
  // The same bits wherever the call's stack frame lies (what makes 1 and 2 threads agree exactly).
  {
    RbfPolicy<4, 2> p = plain;
    VectorX th(60);
    fill_normal(th, rng);
    p.set_theta(th);
    for (int t = 0; t < 20; ++t) {
      const Vector<4> x = region.sample(rng);
      const Vector<2> u = p.act(x);
      for (int bytes = 16; bytes <= 64; bytes += 16)
        CHECK_MSG(act_shifted(p, x, bytes) == u, "stack shifted by " << bytes);
    }
  }
  // Structured multipliers carry u_m itself: m = [u_m; b / (||b||^2 + floor)].
  const Vector<4> x(0.3, -0.2, 0.1, 0.4);
  const auto m = MinNormStructure<std::remove_const_t<Ctrl>>{u_m}(x);
  CHECK_MATRIX_NEAR(m.head<2>(), u_m.act(x), 1e-12);
  RbfPolicy<4, 2> p2 = plain;
  CHECK_THROWS(p2.set_theta(VectorX::Zero(3)));
  VectorX nan_theta = VectorX::Zero(60);
  nan_theta(0) = std::nan("");
  CHECK_THROWS(p2.set_theta(nan_theta));
  // RBF values: 1 at a centre's own location is the maximum; all values in (0, 1].
  const VectorX phi = plain.basis().evaluate(x);
  CHECK(phi.maxCoeff() <= 1.0 && phi.minCoeff() > 0.0);
  return minnorm_test::report();
}
