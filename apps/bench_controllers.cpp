// bench_controllers: is the learned controller cheaper than solving the CLF-QP online? (the
// paper's premise: CLF controllers must run at 1 kHz or more). Per-call time over the same recorded states
// (a walk of the x2 Bullet plant under the true-model controller) of
//   learned     u_m (law (a) on the x1 model, 150 N m box) + 40 N m tanh(MLP 2x64 tanh + LayerNorm), as
//               train_rabbit trains and simulate_rabbit --controller learned runs it;
//   true        the true-model (x2) min-norm controller in closed form (and, as a reference, with the box
//               solved exactly by control/min_norm.hpp);
//   clf_qp      the online CLF-QP with a slack (rabbit/clf_qp_controller.hpp): min ||u||^2 + p delta^2 s.t.
//               L_f V + L_g V u + (c3/eps) V <= delta, |u_j| <= 150 N m, on the x2 model's Lie derivatives,
//               solved by control/dense_qp.hpp each call (HZD terms + assembly + factor + solve).
// Calls are timed in batches of consecutive states; the quoted figures are medians and quartiles of the
// per-call times of the batches. Writes summary.json.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "minnorm/core/statistics.hpp"
#include "minnorm/io/bench.hpp"
#include "minnorm/io/cli.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm/rabbit/clf_qp_controller.hpp"
#include "minnorm/rabbit/controllers.hpp"
#include "minnorm/rabbit/model_files.hpp"
#include "minnorm_bullet/rabbit_policy_file.hpp"
#include "minnorm_bullet/rabbit_training.hpp"
#include "minnorm_experiments/walk_report.hpp"

namespace {
using namespace minnorm;
using namespace minnorm::experiments;
using rabbit::Q;
using rabbit::U;
using Clock = std::chrono::steady_clock;

}  // namespace

int main(int argc, char** argv) {
  return io::run_app("bench_controllers", [&] {
    int states = 10000, repeats = 20, batch = 100;
    long seed = 1;
    double slack_weight = 1e10, torque_limit = 150, residual_limit = 0;
    std::string policy_file, out = "out/bench_controllers";
    rabbit::RabbitModelFiles files;
    io::Cli cli("bench_controllers",
                "Per-call time of the learned RABBIT controller, the true-model CLF controller in closed form and\n"
                "the online torque-bounded CLF-QP with a slack (dense_qp.hpp), over states recorded from a walk of\n"
                "the x2 Bullet plant under the true-model controller. Medians and quartiles of batches of calls.");
    cli.add("states", states, "recorded states to evaluate every controller on", 100, 10'000'000)
        .add("repeats", repeats, "passes over all states (every pass times every controller, interleaved)", 1, 10000)
        .add("batch", batch, "consecutive states per timing (the per-call time is a batch's time / batch)", 1, 100000)
        .add("seed", seed, "seed of the untrained network (without --policy) and of any extra recording starts", 0L,
             std::numeric_limits<long>::max())
        .add("policy", policy_file, "policy.ckpt of train_rabbit; empty: a seeded untrained network of the same shape")
        .add("residual-limit", residual_limit,
             "residual bound S of the learned controller, N m: 0 takes the --policy file's (without --policy: "
             "train_rabbit's default); another value must agree with the file's",
             0.0, 150.0)
        .add("slack-weight", slack_weight, "p in min ||u||^2 + p delta^2 of the CLF-QP", 1e-6, 1e15)
        .add("torque-limit", torque_limit, "per-joint torque bound of the bounded controllers, N m", 1.0, 1e4)
        .add("out", out, "output directory (summary.json)");
    files.add_flags(cli);
    if (!cli.parse(argc, argv)) return 0;
    if (batch > states)
      throw io::UsageError("--batch " + std::to_string(batch) + " exceeds --states " + std::to_string(states));
    files.load();
    // The learned controller: a train_rabbit checkpoint (checked before any work), or an untrained network
    // of the same shape.
    SquashedGaussianPolicy<float> actor =
        make_sac_actor<float>(bullet::rabbit_sac_config(static_cast<std::uint64_t>(seed)));
    if (!policy_file.empty()) {
      bullet::RabbitPolicy p;
      io::load_flag_file("--policy", [&] { p = bullet::load_rabbit_policy(policy_file, residual_limit); });
      actor = p.actor, residual_limit = p.residual_limit;
    } else if (residual_limit == 0) {
      residual_limit = bullet::default_rabbit_train_config().env.residual_limit;
    }
    const auto dir = io::prepare_out_dir(out);
    io::OutputSet outputs(dir);  // clears what a killed run left; summary.json appears at publish()

    const rabbit::Gait gait = files.gait;
    const rabbit::Model truth = files.model(2.0);
    torque_limit = truth.torque_box(torque_limit);  // the model's effort limit caps the flag
    rabbit::ControllerConfig free_cc, bounded_cc;
    bounded_cc.torque_limit = torque_limit;
    const rabbit::RabbitController true_closed(truth, gait, free_cc), true_bounded(truth, gait, bounded_cc);

    // Record the states: the x2 plant under the true-model controller (box-bounded, as it walks), from the
    // published start; should a walk end early, more walks from perturbed starts (seeded) fill the rest.
    bullet::RabbitEnvConfig ec;
    ec.plant_mass_scale = 2.0;
    ec.torque_limit = torque_limit;
    bullet::use_model_files(ec, files);
    std::vector<Q> qs, vs;
    qs.reserve(static_cast<size_t>(states)), vs.reserve(static_cast<size_t>(states));
    int walks = 0, steps_recorded = 0;
    const auto rec0 = Clock::now();
    while (static_cast<int>(qs.size()) < states) {
      Q q0 = gait.q0, v0 = gait.dq0;
      if (walks > 0)
        bullet::perturbed_start(truth, gait, derive_seed(static_cast<std::uint64_t>(seed), walks), 0.0125, 0.05, q0,
                                v0);
      const int need = states - static_cast<int>(qs.size());
      const bullet::WalkResult w = bullet::rabbit_walk(
          ec, [&](const Q& q, const Q& v) { return true_bounded.act(q, v); }, q0, v0, need / 300 + 3, true);
      for (const auto& s : w.samples) {
        if (static_cast<int>(qs.size()) == states) break;
        qs.push_back(s.q), vs.push_back(s.qdot);
      }
      steps_recorded += w.steps_walked;
      ++walks;
      if (walks > 1000) throw std::runtime_error("could not record the states (every walk falls at once)");
    }
    const double record_seconds = std::chrono::duration<double>(Clock::now() - rec0).count();

    const bullet::LearnedRabbitController<float> learned(actor, gait, residual_limit, torque_limit, files.model());
    bullet::LearnedRabbitController<float>::Workspace learned_ws;  // this thread's: the timed calls allocate nothing
    rabbit::ClfQpController clf_qp(truth, gait, bounded_cc.clf, slack_weight, torque_limit);

    // Agreement of the CLF-QP with the exact bounded min-norm solution (huge p: they should agree where the
    // constraint can be met within the box), and the slack it takes.
    double max_diff = 0, max_delta = 0;
    int qp_failures = 0, infeasible_states = 0;
    std::vector<rabbit::ControlOutput> lie(qs.size());
    // The learned controller's observations, for timing its network alone.
    nn::MlpWorkspace<float> ws;
    actor.net().make_workspace(ws, 1);
    nn::Mat<float> obs(bullet::rabbit_obs_dim, static_cast<Eigen::Index>(qs.size())), act;
    const rabbit::RabbitController nominal(files.model(), gait, bounded_cc);
    for (size_t k = 0; k < qs.size(); ++k) {
      lie[k] = true_bounded.evaluate(qs[k], vs[k]);
      const rabbit::ControlOutput o = nominal.evaluate(qs[k], vs[k]);
      obs.col(static_cast<Eigen::Index>(k)) =
          bullet::rabbit_observation(qs[k], vs[k], o.u, o.tau, residual_limit).cast<float>();
      const U u_qp = clf_qp.act(qs[k], vs[k]);
      qp_failures += !clf_qp.last_ok();
      max_delta = std::max(max_delta, clf_qp.last_delta());
      if (!lie[k].feasible)
        ++infeasible_states;
      else
        max_diff = std::max(max_diff, (u_qp - lie[k].u).cwiseAbs().maxCoeff());
    }

    struct Bench {
      const char* key;
      const char* what;
      std::function<U(size_t)> call;
      std::vector<double> per_call;  // seconds, one per batch
    };
    std::vector<Bench> benches = {
        {"learned",
         "learned: u_m (x1, bounded) + MLP residual",
         [&](size_t k) { return learned.act(qs[k], vs[k], learned_ws); },
         {}},
        {"true_closed_form",
         "true-model (x2) min-norm, closed form",
         [&](size_t k) { return true_closed.act(qs[k], vs[k]); },
         {}},
        {"true_bounded",
         "true-model (x2) min-norm, exact box (min_norm_bounded)",
         [&](size_t k) { return true_bounded.act(qs[k], vs[k]); },
         {}},
        {"clf_qp",
         "online CLF-QP with slack (HZD terms + dense_qp)",
         [&](size_t k) { return clf_qp.act(qs[k], vs[k]); },
         {}},
        {"qp_solve_only",
         "the QP alone (given L_f V, L_g V; part of clf_qp)",
         [&](size_t k) { return clf_qp.solve(lie[k].a, lie[k].lg_v); },
         {}},
        {"mlp_only",
         "the MLP alone (given the observation; part of learned)",
         [&](size_t k) {
           actor.mean_action(obs.col(static_cast<Eigen::Index>(k)), ws, act);
           return U(act.col(0).cast<double>());
         },
         {}},
    };
    const size_t n = qs.size(), nb = n / static_cast<size_t>(batch);
    const auto bench0 = Clock::now();
    for (int rep = 0; rep < repeats; ++rep)
      for (Bench& b : benches)  // interleaved, so a busy spell of the machine touches all alike
        for (size_t j = 0; j < nb; ++j) {
          const size_t k0 = j * static_cast<size_t>(batch);
          const auto t0 = Clock::now();
          for (size_t k = k0; k < k0 + static_cast<size_t>(batch); ++k) io::do_not_optimize(b.call(k));
          b.per_call.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / batch);
        }
    const double bench_seconds = std::chrono::duration<double>(Clock::now() - bench0).count();

    io::Json j;
    j.set("states", static_cast<int>(n)).set("repeats", repeats).set("batch", batch).set("seed", seed);
    j.set("timings_per_controller", static_cast<long>(benches[0].per_call.size()));
    j.set("policy",
          policy_file.empty() ? std::string("untrained (seeded); timing does not depend on the weights") : policy_file);
    j.set("slack_weight", slack_weight).set("torque_limit", torque_limit).set("residual_limit", residual_limit);
    j.set("recorded_from", "x2 Bullet plant, true-model controller (law a, bounded)")
        .set("recording_walks", walks)
        .set("recording_steps_walked", steps_recorded)
        .set("recording_seconds", record_seconds)
        .set("bench_seconds", bench_seconds);
    j.set("qp_max_abs_diff_to_min_norm_bounded", max_diff).set("qp_max_slack", max_delta);
    j.set("qp_failures", qp_failures).set("states_box_cannot_meet_clf", infeasible_states);
    std::printf("%zu states recorded from %d walk(s) of the x2 plant (true-model controller, %d steps) in %.1f s\n", n,
                walks, steps_recorded, record_seconds);
    std::printf("learned policy: %s\n", policy_file.empty()
                                            ? "untrained, seeded (timing does not depend on the weights)"
                                            : policy_file.c_str());
    std::printf("%-56s %9s %9s %9s %9s\n", ("per call, us (batches of " + std::to_string(batch) + " calls)").c_str(),
                "q1", "median", "q3", "of 1 ms");
    Quartiles learned_q{}, qp_q{};
    for (const Bench& b : benches) {
      const Quartiles qt = quartiles(b.per_call);
      if (std::string(b.key) == "learned") learned_q = qt;
      if (std::string(b.key) == "clf_qp") qp_q = qt;
      io::Json m;
      m.set("median_us", 1e6 * qt.median).set("q1_us", 1e6 * qt.q1).set("q3_us", 1e6 * qt.q3);
      m.set("share_of_1ms", qt.median / 1e-3).set("what", b.what);
      j.set(b.key, m);
      std::printf("%-56s %9.3f %9.3f %9.3f %8.2f%%\n", b.what, 1e6 * qt.q1, 1e6 * qt.median, 1e6 * qt.q3,
                  100 * qt.median / 1e-3);
    }
    const double ratio = learned_q.median / qp_q.median;
    j.set("ratio_learned_to_clf_qp", ratio).set("learned_under_10us", learned_q.median < 10e-6);
    j.write(outputs.path("summary.json"));
    outputs.publish();
    std::printf("learned / online CLF-QP (medians): %.3f; learned median %s 10 us\n", ratio,
                learned_q.median < 10e-6 ? "under" : "NOT under");
    std::printf(
        "CLF-QP vs exact bounded min-norm: max |du| %.2g N m, max slack %.2g; %d QP failures; %d states "
        "where the box cannot meet the CLF constraint\n",
        max_diff, max_delta, qp_failures, infeasible_states);
    std::printf("%d timings of %d calls per controller in %.1f s; wrote %s\n",
                static_cast<int>(benches[0].per_call.size()), batch, bench_seconds, (dir / "summary.json").c_str());
    return 0;
  });
}
