// three_link_arm: "your own system, in one file" (docs/tutorial.md). A planar three-link arm, fully actuated, balanced
// upright with an unknown payload at its tip: the model has none, the true plant carries --payload kg. Write the
// dynamics (ControlAffineSystem), take the CLF from PD gains, learn from transitions (ClfTermsFit: the CLF terms a and
// b, then the exact min-norm law; or LocalModelFit: u = u_m + delta_u(x, theta) on the structured basis), and count
// the starts that converge.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>
#include <vector>

#include "minnorm/io/cli.hpp"
#include "minnorm/io/memory_budget.hpp"
#include "minnorm/minnorm.hpp"

using namespace minnorm;

// Point masses m_i at the ends of massless links l_i; q_i relative to the previous link (q_1 from the upward
// vertical), so link i's absolute angle is phi_i = q_1 + ... + q_i and its end sits at sum_j l_j (sin phi_j, cos
// phi_j).
// M = sum_i m_i J_i'J_i and M qdd + sum_i m_i J_i' Jdot_i qd + G = u, from the point masses' accelerations.
class ThreeLinkArm {
 public:
  static constexpr int nx = 6, nu = 3;
  using State = Vector<6>;
  using Input = Vector<3>;
  ThreeLinkArm(Vector<3> m, Vector<3> l) : m_(m), l_(l) {}

  State f(const State& x) const { return dynamics(x, Input::Zero()); }
  Matrix<6, 3> g(const State& x) const {
    Matrix<6, 3> G = Matrix<6, 3>::Zero();
    G.bottomRows<3>() = terms(x).M.inverse();
    return G;
  }
  State dynamics(const State& x, const Input& u) const {
    const Terms t = terms(x);
    State xd;
    xd << x.tail<3>(), t.M.ldlt().solve(u - t.h);
    return xd;
  }

 private:
  struct Terms {
    Matrix<3, 3> M;
    Vector<3> h;  // Coriolis, centrifugal and gravity terms
  };
  Terms terms(const State& x) const {
    Vector<3> phi, phid;
    phi << x(0), x(0) + x(1), x(0) + x(1) + x(2);
    phid << x(3), x(3) + x(4), x(3) + x(4) + x(5);
    Terms t{Matrix<3, 3>::Zero(), Vector<3>::Zero()};
    for (int i = 0; i < 3; ++i) {
      Matrix<2, 3> J = Matrix<2, 3>::Zero();      // d(end of link i) / dq: q_k turns links k..i
      Vector<2> centripetal = Vector<2>::Zero();  // Jdot_i qd
      for (int j = 0; j <= i; ++j) {
        const Vector<2> along(std::sin(phi(j)), std::cos(phi(j))), across(std::cos(phi(j)), -std::sin(phi(j)));
        for (int k = 0; k <= j; ++k) J.col(k) += l_(j) * across;
        centripetal -= l_(j) * phid(j) * phid(j) * along;
      }
      t.M += m_(i) * J.transpose() * J;
      t.h += m_(i) * J.transpose() * (centripetal + Vector<2>(0.0, 9.81));
    }
    return t;
  }
  Vector<3> m_, l_;
};
static_assert(ControlAffineSystem<ThreeLinkArm>);

int main(int argc, char** argv) {
  return io::run_app("three_link_arm", [&] {
    double payload = 1.0, lambda = 1e4, level = 1.0, horizon = 4.0, ratio = 0.1, rate = 0.0, control_dt = 1e-4;
    std::string sigma = "decrease", learner = "fit";
    int epochs = 1200, centres = 16, starts = 50, threads = 2;
    double max_memory_gb = io::default_max_memory_gb;
    ClfTermsFitConfig terms_cfg;
    terms_cfg.centres = 48;  // over q in 3-D: 45 parameters each
    std::uint64_t seed = 1;
    io::Cli cli("three_link_arm",
                "Learn a controller that balances a three-link arm upright with an unknown payload\n"
                "at its tip, from one-step transitions (docs/tutorial.md).");
    cli.add("payload", payload, "payload at the tip of the true arm, unknown to the model (kg)", 0.0, 100.0)
        .add("learner", learner,
             "fit (penalty loss, structured basis) or terms (CLF terms + exact min-norm law: "
             "as u*, it does not stabilize this arm)",
             {"terms", "fit"})
        .add("terms-centres", terms_cfg.centres, "terms: RBF centres over q", 1, 512)
        .add("terms-width", terms_cfg.width, "terms: RBF width over q (rad)", 1e-3, 100.0)
        .add("margin", terms_cfg.margin, "terms: the law asks dV/dt <= -(1 + margin) sigma", 0.0, 100.0)
        .add("epochs", epochs, "training epochs of 50 one-step transitions (1 ms each)", 1, 1000000)
        .add("centres", centres, "fit: RBF centres (18 parameters each)", 1, 2000)
        .add("lambda", lambda, "penalty weight lambda", 1e-6, 1e8)
        .add("sigma", sigma, "required decrease: rate V (exponential) or x'Qx (decrease, the PD loop's own)",
             {"decrease", "exponential"})
        .add("rate", rate, "exponential: the rate (1/s); 0: lambda_min(Q) / lambda_max(P)", 0.0, 1e3)
        .add("level", level, "level c of the region W^c = {V <= c}", 1e-3, 100.0)
        .add("starts", starts, "closed-loop starts, uniform in W^c", 1, 100000)
        .add("horizon", horizon, "stabilized: V(horizon) < ratio V(x0) (s)", 1e-3, 1e3)
        .add("control-dt", control_dt, "closed loop: the controller is updated every control-dt (s)", 1e-6, 0.1)
        .add("ratio", ratio, "stabilized: V(horizon) < ratio V(x0)", 1e-12, 1.0)
        .add("threads", threads, "worker threads", 1, 256)
        .add("seed", seed, "random seed (training data and RBF centres)")
        .add("max-memory-gb", max_memory_gb, "refuse a run whose estimated memory exceeds this many GB", 0.01, 1e6);
    if (!cli.parse(argc, argv)) return 0;

    const Vector<3> links(0.6, 0.5, 0.4), masses(1.0, 1.0, 0.5);
    const ThreeLinkArm model(masses, links), truth(masses + Vector<3>(0, 0, payload), links);
    PdLyapunovClfConfig<3> clf_cfg;  // P from Kp = I, Kd = 2I, Q = I
    clf_cfg.level = level;
    clf_cfg.sigma = sigma == "decrease" ? PdSigma::closed_loop_decrease : PdSigma::exponential;
    clf_cfg.rate = rate;
    const QuadraticClf<6> clf = pd_lyapunov_clf<3>(clf_cfg);
    const EllipsoidSampler<6> region(clf.P(), clf.level());
    const MinNormController u_m(model, clf), u_star(truth, clf);  // u_star: for comparison only
    using Structure = MinNormStructure<decltype(u_m)>;
    const ResidualPolicy policy(u_m,
                                RbfPolicy<6, 3, Structure>(RbfBasis<6>(region, centres, 1.5, seed), Structure{u_m}));
    const SimulatedPlant<ThreeLinkArm> plant(truth, 0.001, 2);  // the learner sees only its transitions
    const auto problem = make_penalty_problem(policy, plant, clf, region, lambda);
    using Fit = LocalModelFit<std::decay_t<decltype(problem)>>;
    if (learner == "fit")  // it keeps every probed state, and P x P matrices: checked before the training
      io::require_memory(Fit::estimated_bytes(policy.num_params(), epochs, LocalModelFitConfig{}.rollouts),
                         max_memory_gb, "--centres " + std::to_string(centres) + " --epochs " + std::to_string(epochs));
    Rng rng(seed);
    const auto train = [&](auto& l) {
      train_learner(l, epochs, rng);
      return std::pair{l.controller(), l.env_steps()};
    };
    const auto run = [&](const auto& learned, long env_steps, int params) {
      // Stabilized: V(T) < ratio V0 on the true arm, the controller updated every 0.1 ms (on the double pendulum u*
      // chatters when held for 1 ms, measured in this project: median V(10 s) / V0 2.4; V(4 s) / V0 0.005 at 0.1 ms).
      Rng eval_rng(20200421);
      const auto x0 = region.sample(eval_rng, starts);
      const auto report = [&](const char* name, const auto& ctrl) {
        auto r = closed_loop_ratios(truth, ctrl, clf, x0, {horizon}, control_dt, threads);
        const double share = share_below(r, 0, ratio);
        std::vector<double> v;
        for (const auto& ri : r) v.push_back(std::isfinite(ri[0]) ? ri[0] : HUGE_VAL);
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        std::printf("%-14s stabilized %.2f  median V(T)/V0 %.3g\n", name, share, v[v.size() / 2]);
      };
      const auto model_only = [&](const Vector<6>& x) { return u_m.act(x); };
      const auto true_min_norm = [&](const Vector<6>& x) { return u_star.act(x); };
      const auto err = controller_errors(learned, true_min_norm, region.sample(eval_rng, 1000));
      std::printf("%s: %d parameters, %ld transitions (%.0f s of data); R_total against u* %.3f\n", learner.c_str(),
                  params, env_steps, env_steps * plant.dt(), err.R_total);
      std::printf("stabilized: V(%g s) < %g V(x0) on the true arm, from %d starts uniform in W^c\n", horizon, ratio,
                  starts);
      report("learned", learned);
      report("model-only", model_only);
      report("true min-norm", true_min_norm);
    };
    if (learner == "terms") {
      ClfTermsFit terms(problem, terms_cfg, rng);
      const auto [ctrl, steps] = train(terms);
      run(ctrl, steps, terms.terms()->num_params());
    } else {
      LocalModelFitConfig cfg;
      cfg.quad_states = 8000;
      cfg.solver.threads = threads;
      LocalModelFit fit(problem, cfg, rng);
      const auto [ctrl, steps] = train(fit);
      run(ctrl, steps, policy.num_params());
    }
    return 0;
  });
}
