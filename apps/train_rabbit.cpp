// train_rabbit: learn the residual delta_u of u = u_m + delta_u for the x2-heavy RABBIT (paper IV-B) with
// SAC on the Bullet plant, keep the best policy by evaluation walks, then compare learned, nominal and
// true-model controllers on the x2 plant from one start. Writes summary.json, policy.ckpt, CSV and SVG.
#include <cstdio>

#include "minnorm/io/cli.hpp"
#include "minnorm/io/progress.hpp"
#include "minnorm/rabbit/model_files.hpp"
#include "minnorm_bullet/rabbit_training.hpp"

int main(int argc, char** argv) {
  using namespace minnorm;
  using rabbit::Q;
  return io::run_app("train_rabbit", [&] {
    long env_steps = 20000, seed = 0;
    double lambda = 1e4, residual_limit = 40, torque_limit = 150;
    int eval_steps = 100, threads = 1, eval_walk = 20;
    long eval_interval = 2000, eval_start_seed = 5;
    std::string out = "out/rabbit_train";
    bool quiet = false;
    rabbit::RabbitModelFiles files;
    io::Cli cli("train_rabbit",
                "Learn the residual of the nominal min-norm controller for RABBIT with every mass doubled (SAC on\n"
                "the Bullet plant, one walking step per episode), then evaluate learned / nominal / true-model.");
    cli.add("env-steps", env_steps, "training environment steps (1 ms each)", 1L, 10'000'000L)
        .add("seed", seed, "seed of the networks, the exploration and the training starts", 0L,
             std::numeric_limits<long>::max())
        .add("lambda", lambda, "penalty weight on max(0, Delta~) (FACTS 6: above the CLF-QP multiplier 1e4)", 0.0, 1e9)
        .add("residual-limit", residual_limit, "bound S of the learned residual per joint, N m", 1e-3, 150.0)
        .add("torque-limit", torque_limit,
             "actuator box |u_j| <= limit, N m: the learned u is clipped to it by construction, and the nominal "
             "and true-model references use the bounded min-norm law",
             1.0, 1e4)
        .add("eval-steps", eval_steps, "walking steps of the final evaluation", 1, 100000)
        .add("eval-interval", eval_interval, "env steps between evaluation walks during training", 1L, 10'000'000L)
        .add("eval-walk", eval_walk, "step cap of one evaluation walk during training", 1, 10000)
        .add("eval-start-seed", eval_start_seed, "perturbed start (0.025 rad, 0.1 rad/s) of the final evaluation; -1: the published state",
             -1L, std::numeric_limits<long>::max())
        .add("threads", threads, "worker threads (accepted; the run is single-threaded and does not depend on it)", 1,
             256)
        .add("out", out, "output directory")
        .add_switch("quiet", quiet, "no progress output");
    files.add_flags(cli);
    if (!cli.parse(argc, argv)) return 0;
    files.load();
    const auto dir = io::prepare_out_dir(out);
    // Every output, the best-so-far policy.ckpt included, is written into a staging folder and published
    // at the end (io/atomic_file.hpp): an interrupted run leaves the previous run's files as they were.
    io::OutputSet outputs(dir);
    const auto wall0 = std::chrono::steady_clock::now();

    bullet::RabbitTrainConfig tc;
    tc.env_steps = env_steps;
    tc.seed = static_cast<std::uint64_t>(seed);
    tc.env.lambda = lambda;
    tc.env.residual_limit = residual_limit;
    tc.env.torque_limit = torque_limit;
    tc.eval_interval = eval_interval;
    tc.eval_walk_steps = eval_walk;
    tc.env.base_model = files.model();
    tc.env.plant.gait = files.gait;
    tc.env.plant.toe_radius = files.description.toe_radius;
    tc.best_path = outputs.path("policy.ckpt");
    learn::Sac<float> sac(bullet::rabbit_sac_config(tc.seed));
    io::ProgressBar bar(env_steps, "train", !quiet);
    const bullet::RabbitTrainResult tr =
        bullet::train_rabbit(sac, tc, [&](long long k, long episodes, double mean_r, int walk) {
          char info[160];
          std::snprintf(info, sizeof info, "ep %ld  mean r %.3f  walk %d", episodes, mean_r, walk);
          bar.update(static_cast<long>(k), info);
        });
    bar.finish();

    // The kept policy (best evaluation walk) from policy.ckpt.
    learn::Sac<float> best(bullet::rabbit_sac_config(tc.seed));
    learn::load_sac_checkpoint(tc.best_path, best, nullptr);

    // Final evaluation: the three controllers on the x2 plant from the same start.
    const auto eval0 = std::chrono::steady_clock::now();
    const rabbit::Gait& gait = tc.env.plant.gait;
    const rabbit::Model plant_model = files.model(tc.env.plant_mass_scale);
    Q q0 = gait.q0, v0 = gait.dq0;
    if (eval_start_seed >= 0)
      bullet::perturbed_start(plant_model, gait, static_cast<std::uint64_t>(eval_start_seed), tc.eval_sq,
                              tc.eval_sv, q0, v0);
    const rabbit::ControllerConfig cc = bullet::RabbitEnv::nominal_config(tc.env);
    const rabbit::RabbitController nominal(files.model(), gait, cc), truth(plant_model, gait, cc);
    struct Run {
      const char* name;
      bullet::WalkController c;
      bullet::WalkResult r;
    };
    std::vector<Run> runs = {{"learned", bullet::learned_walk_controller(best, tc.env), {}},
                             {"nominal", [&](const Q& q, const Q& v) { return nominal.act(q, v); }, {}},
                             {"true", [&](const Q& q, const Q& v) { return truth.act(q, v); }, {}}};
    long long final_eval_steps = 0;
    for (Run& r : runs) {
      r.r = bullet::rabbit_walk(tc.env, r.c, q0, v0, eval_steps, true);
      final_eval_steps += static_cast<long long>(r.r.samples.size());
    }
    const double final_eval_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - eval0).count();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

    io::Json j;
    j.set("env_steps", tr.env_steps)
        .set("eval_env_steps", tr.eval_env_steps + final_eval_steps)
        .set("training_eval_env_steps", tr.eval_env_steps)
        .set("final_eval_env_steps", final_eval_steps)
        .set("data_seconds", tr.env_steps * bullet::RabbitPlant::dt)
        .set("wall_seconds", wall)
        .set("lambda", lambda)
        .set("residual_limit", residual_limit)
        .set("torque_limit", torque_limit)
        .set("seed", seed)
        .set("threads", threads)
        .set("eval_steps", eval_steps)
        .set("eval_start_seed", eval_start_seed)
        .set("best_policy_env_step", tr.best_at)
        .set("best_eval_score", tr.best_score)
        .set("sac_updates", tr.updates)
        .set("model", files.model_path)
        .set("gait", files.gait_path);
    io::Json time;
    time.set("plant", tr.plant_seconds)
        .set("controller", tr.controller_seconds)
        .set("sac", tr.sac_seconds)
        .set("training_evaluation_walks", tr.eval_seconds)
        .set("final_evaluation", final_eval_seconds);
    j.set("time_seconds", time);
    for (const Run& r : runs) {
      io::Json m;
      m.set("steps_walked", r.r.steps_walked)
          .set("fell", r.r.fell)
          .set("tracking_error_rms", r.r.tracking_error_rms)
          .set("torque_rms", r.r.torque_rms)
          .set("mean_speed", r.r.mean_speed)
          .set("torque_peak", r.r.torque_peak)
          .set("fall_time", r.r.fall_time)
          .set("fall_reason", r.r.fall_reason)
          .set("sim_seconds", r.r.sim_seconds);
      j.set(r.name, m);
    }
    j.write(outputs.path("summary.json"));

    // learning_curve: one row per episode, plus the evaluation walks.
    {
      io::CsvWriter csv(outputs.path("learning_curve.csv"),
                        {"env_step", "episode", "episode_return", "mean_reward", "length", "fell", "stepped"});
      for (const auto& p : tr.curve)
        csv.row({static_cast<double>(p.env_step), static_cast<double>(p.episode), p.episode_return, p.mean_reward,
                 static_cast<double>(p.length), p.fell ? 1.0 : 0.0, p.stepped ? 1.0 : 0.0});
      io::CsvWriter ev(outputs.path("eval_walks.csv"), {"env_step", "score", "min_steps_walked", "kept"});
      for (const auto& e : tr.evals)
        ev.row({static_cast<double>(e.env_step), static_cast<double>(e.score),
                static_cast<double>(*std::min_element(e.steps_walked.begin(), e.steps_walked.end())),
                e.kept ? 1.0 : 0.0});
      csv.close(), ev.close();
      io::Series r{"mean reward per step (episode)", {}, {}}, w{"evaluation walk (min over starts)", {}, {}};
      for (const auto& p : tr.curve) r.x.push_back(static_cast<double>(p.env_step)), r.y.push_back(p.mean_reward);
      for (const auto& e : tr.evals)
        w.x.push_back(static_cast<double>(e.env_step)),
            w.y.push_back(*std::min_element(e.steps_walked.begin(), e.steps_walked.end()));
      io::Figure fig;
      fig.title = "train_rabbit seed " + std::to_string(seed);
      fig.panels.push_back({"reward", "env steps", "mean reward", {r}});
      fig.panels.push_back({"walk length", "env steps", "steps walked", {w}});
      io::write_svg(outputs.path("learning_curve.svg"), fig);
    }
    // comparison: ||y|| and ||u|| over the first 4 s (NaN after a fall).
    {
      std::vector<std::string> h = {"t"};
      for (const Run& r : runs) h.push_back(std::string("y_") + r.name), h.push_back(std::string("u_") + r.name);
      io::CsvWriter csv(outputs.path("comparison.csv"), h);
      io::Figure fig;
      fig.title = "x2 plant: learned, nominal and true-model controllers";
      io::Panel py{"tracking error", "t (s)", "||y|| (rad)", {}}, pu{"control effort", "t (s)", "||u|| (N m)", {}};
      for (const Run& r : runs) {
        io::Series sy{r.name, {}, {}}, su{r.name, {}, {}};
        for (size_t k = 0; k < r.r.samples.size() && r.r.samples[k].t < 4.0; ++k) {
          sy.x.push_back(r.r.samples[k].t), sy.y.push_back(r.r.samples[k].y.norm());
          su.x.push_back(r.r.samples[k].t), su.y.push_back(r.r.samples[k].u.norm());
        }
        py.series.push_back(sy), pu.series.push_back(su);
      }
      for (int k = 0; k < 4000; ++k) {
        std::vector<double> row = {k * bullet::RabbitPlant::dt};
        for (const Run& r : runs) {
          const bool have = k < static_cast<int>(r.r.samples.size());
          row.push_back(have ? r.r.samples[k].y.norm() : std::nan(""));
          row.push_back(have ? r.r.samples[k].u.norm() : std::nan(""));
        }
        csv.row(row);
      }
      csv.close();
      fig.panels.push_back(py), fig.panels.push_back(pu);
      io::write_svg(outputs.path("comparison.svg"), fig);
    }
    outputs.publish();

    std::printf("trained %lld env steps (%.1f s of data), %lld updates; best policy at %lld (eval score %d)\n",
                tr.env_steps, tr.env_steps * 1e-3, tr.updates, tr.best_at, tr.best_score);
    for (const Run& r : runs)
      std::printf("%-8s %4d steps%s  ||y|| rms %.4f  torque rms %.2f  peak %.1f  speed %.3f m/s\n", r.name,
                  r.r.steps_walked, r.r.fell ? (" (fell: " + r.r.fall_reason + ")").c_str() : "",
                  r.r.tracking_error_rms, r.r.torque_rms, r.r.torque_peak, r.r.mean_speed);
    std::printf("wall %.1f s: plant %.1f, controller %.1f, SAC %.1f, training evaluation walks %.1f, final %.1f\n",
                wall, tr.plant_seconds, tr.controller_seconds, tr.sac_seconds, tr.eval_seconds, final_eval_seconds);
    std::printf("wrote %s\n", out.c_str());
    return 0;
  });
}
