// train_rabbit: learn the residual delta_u of u = u_m + delta_u for the x2-heavy RABBIT (paper IV-B) with SAC on
// the Bullet plant, keep the best policy by selection walks from several perturbed starts, then walk the kept
// policy, the nominal and the true-model controllers from the evaluation starts (rabbit_report.hpp). Writes
// summary.json, policy.ckpt, CSV and SVG. --threads runs the walks on threads (same numbers for any count).
#include <cstdio>
#include <filesystem>
#include <thread>

#include "minnorm/io/cli.hpp"
#include "minnorm/io/progress.hpp"
#include "minnorm/rabbit/model_files.hpp"
#include "minnorm_experiments/rabbit_report.hpp"
#include "minnorm_experiments/rabbit_restarts.hpp"

int main(int argc, char** argv) {
  using namespace minnorm;
  return io::run_app("train_rabbit", [&] {
    bullet::RabbitTrainConfig tc = bullet::default_rabbit_train_config();
    SacConfig sc = bullet::rabbit_sac_config(0);
    experiments::RabbitEvaluationConfig evc;
    long env_steps = static_cast<long>(tc.env_steps), seed = 0, eval_interval = static_cast<long>(tc.eval_interval);
    long eval_start_seed = static_cast<long>(evc.first_start_seed), warmup = sc.warmup_steps;
    int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    int selection_starts = static_cast<int>(tc.eval_start_seeds.size()), restarts = 1;
    experiments::RabbitScreenConfig screen;
    std::string out = "out/rabbit_train", snapshot_dir;
    bool quiet = false;
    rabbit::RabbitModelFiles files;
    bullet::RabbitEnvConfig& ec = tc.env;
    io::Cli cli("train_rabbit",
                "Learn the residual of the nominal min-norm controller for RABBIT with every mass doubled (SAC on\n"
                "the Bullet plant), then evaluate learned / nominal / true-model from perturbed starts.");
    cli.add("env-steps", env_steps, "training environment steps (1 ms each)", 1L, 10'000'000L)
        .add("seed", seed, "seed of the networks, the exploration and the training starts", 0L,
             std::numeric_limits<long>::max())
        .add("lambda", ec.lambda,
             "penalty weight on max(0, Delta~); above the CLF-QP multiplier 2 ||u*|| / ||b|| (about 1e4 along "
             "the x2 gait), else the reward's optimum accepts CLF violations",
             0.0, 1e9)
        .add("phase-rate-weight", ec.phase_rate_weight,
             "weight on (tau_dot - tau_dot_ref(tau))^2 in the reward, tau_dot_ref the phase rate of the nominal "
             "controller's gait on the x1 model: the designed gait's speed (0: the CLF reward alone)",
             0.0, 1e6)
        .add("residual-limit", ec.residual_limit, "bound S of the learned residual per joint, N m", 1e-3, 150.0)
        .add("torque-limit", ec.torque_limit,
             "actuator box |u_j| <= limit, N m: the learned u is clipped to it by construction, and the nominal "
             "and true-model references use the bounded min-norm law",
             1.0, 1e4)
        .add("start-sq", ec.start_sq, "training starts: perturbation of the joint angles, rad (std)", 0.0, 1.0)
        .add("start-sv", ec.start_sv, "training starts: perturbation of the joint velocities, rad/s (std)", 0.0, 10.0)
        .add("published-prob", ec.published_start_prob, "training starts: share from the published state", 0.0, 1.0)
        .add("buffer-prob", ec.buffer_start_prob, "training starts: share from stored post-impact states", 0.0, 1.0)
        .add("chain-prob", ec.chain_prob, "after a step: probability the next episode goes on from there", 0.0, 1.0)
        .add("end-on-lift", ec.end_on_stance_lift,
             "end an episode as a fall after the stance toe is off the "
             "ground this many 1 ms periods (0: never)",
             0, 1000)
        .add("mass-min", ec.link_mass_min,
             "training robots: with --mass-max, each start that is not chained draws "
             "each link's mass independently in [min, max] x the model's (0: every link x2, the paper's plant)",
             0.0, 10.0)
        .add("mass-max", ec.link_mass_max, "training robots: upper end of the link-mass draw (see --mass-min)", 0.0,
             10.0)
        .add("q-noise", ec.noise.sigma_q,
             "training: sensor noise std on every coordinate of q the policy and the "
             "nominal law see, rad (x, z: m)",
             0.0, 1.0)
        .add("qdot-noise", ec.noise.sigma_qdot, "training: sensor noise std on every coordinate of qdot, rad/s (m/s)",
             0.0, 100.0)
        .add("u-noise", ec.noise.sigma_u, "training: actuator noise std added to the torque before the box, N m", 0.0,
             1e4)
        .add("warmup", warmup, "random-action env steps before the first update", 0L, 10'000'000L)
        .add("updates-per-step", sc.updates_per_step, "SAC gradient steps per env step", 0, 64)
        .add("batch", sc.batch_size, "SAC minibatch size", 1, 65536)
        .add("eval-interval", eval_interval, "env steps between selection walks during training", 1L, 10'000'000L)
        .add("eval-walk", tc.eval_walk_steps, "step cap of one selection walk", 1, 10000)
        .add("selection-starts", selection_starts, "perturbed starts of the selection walks (seeds 100, 101, ...)", 1,
             1000)
        .add("gait-starts", tc.gait_starts,
             "the first this many selection starts also walk on the exact x2 plant without noise; each such walk "
             "that reaches the cap with a period-one gait adds its steps to the score (0: walking alone)",
             0, 1000)
        .add("gait-change-limit", tc.gait_change_limit,
             "period one in a gait walk: median Poincare change after its 5th crossing at most this", 0.0, 100.0)
        .add("eval-starts", evc.starts, "perturbed starts of the final evaluation", 1, 100000)
        .add("eval-steps", evc.max_steps, "step cap of the final evaluation walks", 1, 100000)
        .add("eval-start-seed", eval_start_seed,
             "perturbed_start seed of the first evaluation start (0.025 rad, 0.1 rad/s)", 0L,
             std::numeric_limits<long>::max())
        .add("restarts", restarts,
             "training runs, seeds --seed, --seed + 1, ...: the run whose kept policy walks best from the screening "
             "starts (seeds 2000, 2001, ...) on the x2 plant is evaluated and saved (more walks to the cap, then more "
             "of period one, then less torque); K times the env steps and the wall time",
             1, 100)
        .add("screen-starts", screen.starts, "with --restarts: perturbed starts of the screening walks", 1, 1000)
        .add("screen-steps", screen.max_steps, "with --restarts: step cap of a screening walk", 1, 10000)
        .add("snapshots", snapshot_dir, "directory for every selection snapshot as policy_<env step>.ckpt")
        .add("threads", threads, "threads for the walks (selection beside training, final evaluation); same numbers", 1,
             256)
        .add("out", out, "output directory")
        .add_switch("quiet", quiet, "no progress output");
    files.add_flags(cli);
    if (!cli.parse(argc, argv)) return 0;
    files.load();
    if (ec.published_start_prob + ec.buffer_start_prob > 1)
      throw io::UsageError("--published-prob plus --buffer-prob must not exceed 1");
    if (!bullet::valid_link_mass_range(ec.link_mass_min, ec.link_mass_max))
      throw io::UsageError("--mass-min and --mass-max go together, with 0 < min <= max");
    // Both output folders are checked before any work (a bad --snapshots used to fail after the whole training).
    tc.eval_start_seeds = bullet::start_seed_range(bullet::selection_start_seed, selection_starts);
    if (const std::string e = bullet::gait_selection_error(tc); !e.empty())
      throw io::UsageError("--gait-starts, --eval-walk, --selection-starts: " + e);
    if (restarts == 1 && (cli.given("screen-starts") || cli.given("screen-steps")))
      throw io::UsageError("--screen-starts and --screen-steps need --restarts above 1");
    if (seed > std::numeric_limits<long>::max() - (restarts - 1))
      throw io::UsageError("--seed " + std::to_string(seed) + " with --restarts " + std::to_string(restarts) +
                           ": the last run's seed would pass " + std::to_string(std::numeric_limits<long>::max()));
    if (restarts > 1 && !snapshot_dir.empty())
      throw io::UsageError("--snapshots keeps the snapshots of one run, not of --restarts " + std::to_string(restarts));
    if (!snapshot_dir.empty()) io::prepare_out_dir(snapshot_dir, "snapshots");
    const auto dir = io::prepare_out_dir(out);
    // Every output, the best-so-far policy.ckpt included, is written into a staging folder and published
    // at the end (io/atomic_file.hpp): an interrupted run leaves the previous run's files as they were.
    io::OutputSet outputs(dir);
    tc.env_steps = env_steps;
    tc.seed = static_cast<std::uint64_t>(seed);
    tc.eval_interval = eval_interval;
    tc.snapshot_dir = snapshot_dir;
    bullet::use_model_files(tc.env, files);
    tc.best_path = outputs.path("policy.ckpt");
    evc.first_start_seed = static_cast<std::uint64_t>(eval_start_seed);
    evc.threads = threads;
    sc.warmup_steps = warmup;
    io::ProgressBar bar(env_steps * restarts, "train", !quiet);
    long bar_offset = 0;
    auto progress = end_step_callback([&](auto&, const bullet::RabbitTrainStep& i) {
      if (!i.progress_due) return;
      char info[160];
      std::snprintf(info, sizeof info, "ep %ld  mean r %.3f  walk %d", i.sac.episodes, i.mean_reward_recent,
                    i.last_eval_walk);
      bar.update(bar_offset + static_cast<long>(i.sac.env_step), info);
    });
    if (restarts == 1) {
      const experiments::RabbitRun run = experiments::run_rabbit_experiment(tc, sc, evc, progress);
      bar.finish();
      const experiments::RabbitRunInfo info{seed,    threads,          run.wall_seconds,
                                            run.sac, files.model_path, files.gait_path};
      experiments::write_rabbit_report(outputs, tc, run.train, run.evaluation, info);
      outputs.publish();
      experiments::print_rabbit_report(run.train, run.evaluation, info);
    } else {
      // Every run's kept policy is kept beside the report, as restarts/policy_seed<S>.ckpt.
      const auto policy_path = [&](std::uint64_t s) {
        return outputs.path("restarts/policy_seed" + std::to_string(s) + ".ckpt");
      };
      const experiments::RabbitRestarts r = experiments::run_rabbit_restarts_with(
          tc, sc, evc, restarts, screen, policy_path, [&](int k, std::uint64_t) { bar_offset = k * env_steps; },
          bullet::rabbit_train_hook(progress));
      bar.finish();
      const long kept_seed = static_cast<long>(r.screens[static_cast<size_t>(r.kept)].seed);
      std::filesystem::copy_file(policy_path(static_cast<std::uint64_t>(kept_seed)), outputs.path("policy.ckpt"),
                                 std::filesystem::copy_options::overwrite_existing);
      const experiments::RabbitRunInfo info{kept_seed, threads,          r.run.wall_seconds,
                                            r.run.sac, files.model_path, files.gait_path};
      bullet::RabbitTrainConfig kept_tc = tc;
      kept_tc.seed = static_cast<std::uint64_t>(kept_seed);
      const io::Json rj = experiments::restarts_json(r, screen);
      experiments::write_rabbit_report(outputs, kept_tc, r.run.train, r.run.evaluation, info, &rj);
      experiments::write_restarts_csv(outputs.path("restarts.csv"), r);
      outputs.publish();
      experiments::print_restarts(r, screen);
      experiments::print_rabbit_report(r.run.train, r.run.evaluation, info);
    }
    std::printf("wrote %s\n", out.c_str());
    return 0;
  });
}
