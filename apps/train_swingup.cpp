// Soft Actor-Critic on the classic pendulum swing-up (Gym Pendulum-v1), the benchmark that proves
// our SAC: trains for --env-steps, evaluates the deterministic policy every --eval-every steps, and
// writes summary.json, learning_curve.csv and learning_curve.svg to --out.
#include <cmath>
#include <numeric>

#include "minnorm/io/cli.hpp"
#include "minnorm/io/csv.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm/io/memory_budget.hpp"
#include "minnorm/io/progress.hpp"
#include "minnorm/io/svg.hpp"
#include "minnorm/learn/sac_train.hpp"
#include "minnorm/systems/pendulum_swingup.hpp"

using namespace minnorm;

static std::pair<double, double> mean_std(const std::vector<double>& v) {
  const double m = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return {m, std::sqrt(s / static_cast<double>(v.size()))};
}

int main(int argc, char** argv) {
  return io::run_app("train_swingup", [&] {
    long env_steps = 20000, eval_every = 1000, seed = 1;
    int eval_episodes = 10, hidden = 64, layers = 2, updates_per_step = 1;
    double lr = 1e-3;
    long warmup = 1000;
    std::string out = "out/swingup", activation = "tanh";
    bool no_layer_norm = false, quiet = false;
    double max_memory_gb = io::default_max_memory_gb;
    io::Cli cli("train_swingup", "Soft Actor-Critic on the pendulum swing-up (Gym Pendulum-v1).");
    cli.add("env-steps", env_steps, "environment steps to train", 1L, 10'000'000L)
        .add("seed", seed, "seed of networks, exploration and resets", 0L, 1L << 40)
        .add("out", out, "output directory")
        .add("eval-every", eval_every, "env steps between deterministic evaluations", 100L, 10'000'000L)
        .add("eval-episodes", eval_episodes, "episodes per evaluation", 1, 1000)
        .add("hidden", hidden, "width of each hidden layer", 1, 4096)
        .add("layers", layers, "number of hidden layers", 1, 8)
        .add("activation", activation, "hidden activation", {"tanh", "relu"})
        .add_switch("no-layer-norm", no_layer_norm, "drop LayerNorm from the hidden layers")
        .add("lr", lr, "learning rate of actor, critics and temperature", 1e-6, 1.0)
        .add("warmup", warmup, "env steps of uniform random actions before learning", 0L, 10'000'000L)
        .add("updates-per-step", updates_per_step, "gradient steps per env step", 1, 64)
        .add("max-memory-gb", max_memory_gb, "refuse a run whose estimated memory exceeds this many GB", 0.01, 1e6)
        .add_switch("quiet", quiet, "no progress bar");
    if (!cli.parse(argc, argv)) return 0;
    SacConfig cfg;
    cfg.obs_dim = 3, cfg.act_dim = 1;
    cfg.hidden.assign(layers, hidden);
    io::require_memory(sac_memory_bytes(cfg, sizeof(float)), max_memory_gb,
                       "--hidden " + std::to_string(hidden) + " --layers " + std::to_string(layers));
    const auto dir = io::prepare_out_dir(out);
    // Outputs are written into a staging folder and published together at the end (io/atomic_file.hpp): an
    // interrupted run leaves the previous run's learning_curve.csv and summary.json as they were.
    io::OutputSet outputs(dir);

    cfg.activation = nn::parse_activation(activation);
    cfg.layer_norm = !no_layer_norm;
    cfg.actor_lr = cfg.critic_lr = cfg.alpha_lr = lr;
    cfg.warmup_steps = warmup;
    cfg.updates_per_step = updates_per_step;
    cfg.seed = derive_seed(static_cast<std::uint64_t>(seed), 0);
    Sac<float> sac(cfg);
    PendulumSwingup env, eval_env;
    Rng rng(derive_seed(static_cast<std::uint64_t>(seed), 1));

    std::vector<double> curve_step, curve_mean, curve_std, ep_step, ep_return;
    io::CsvWriter csv(outputs.path("learning_curve.csv"),
                      {"env_step", "eval_return_mean", "eval_return_std", "alpha", "critic_loss", "entropy"});
    io::ProgressBar bar(env_steps, "train_swingup", !quiet);
    double last_eval = std::nan("");
    auto run_eval = [&](long long step, const SacUpdateStats* st) {
      Rng eval_rng(derive_seed(static_cast<std::uint64_t>(seed), 1000 + static_cast<std::uint64_t>(step)));
      const auto [m, s] = mean_std(evaluate_sac(sac, eval_env, eval_episodes, eval_rng));
      curve_step.push_back(static_cast<double>(step)), curve_mean.push_back(m), curve_std.push_back(s);
      csv.row({static_cast<double>(step), m, s, sac.alpha(), st ? st->critic_loss : std::nan(""),
               st ? st->entropy : std::nan("")});
      last_eval = m;
    };
    SacUpdateStats last{};
    bool have_stats = false;
    const auto t0 = bar.seconds();
    train_sac(sac, env, env_steps, rng, end_step_callback([&](auto&, const SacStepInfo& info) {
                if (info.update) last = *info.update, have_stats = true;
                if (info.episode_end)
                  ep_step.push_back(static_cast<double>(info.env_step)), ep_return.push_back(info.episode_return);
                if (info.env_step % eval_every == 0) run_eval(info.env_step, have_stats ? &last : nullptr);
                if (info.env_step % 200 == 0) {
                  char buf[96];
                  std::snprintf(buf, sizeof buf, "eval %.0f  alpha %.3f", last_eval, sac.alpha());
                  bar.update(static_cast<long>(info.env_step), buf);
                }
              }));
    bar.finish();
    csv.close();

    // Final evaluation: 10 (or --eval-episodes) deterministic episodes from fresh seeded starts.
    Rng final_rng(derive_seed(static_cast<std::uint64_t>(seed), 999));
    const auto returns = evaluate_sac(sac, eval_env, eval_episodes, final_rng);
    const auto [mean, stdev] = mean_std(returns);
    const double wall = bar.seconds() - t0;

    io::Json j;
    j.set("env", "Pendulum-v1").set("learner", "sac").set("scalar", "float");
    j.set("eval_return_mean", mean).set("eval_return_std", stdev).set("eval_episodes", eval_episodes);
    j.set("eval_returns", returns);
    j.set("env_steps", static_cast<long>(sac.env_steps())).set("updates", static_cast<long>(sac.updates()));
    j.set("wall_seconds", wall).set("seed", seed);
    j.set("best_eval_return_mean", curve_mean.empty() ? mean : *std::max_element(curve_mean.begin(), curve_mean.end()));
    j.set("alpha", sac.alpha()).set("hidden", hidden).set("layers", layers).set("activation", activation);
    j.set("layer_norm", !no_layer_norm).set("lr", lr).set("warmup_steps", warmup);
    j.set("batch_size", cfg.batch_size).set("gamma", cfg.gamma).set("tau", cfg.tau);
    j.set("updates_per_step", updates_per_step).set("target", -200.0).set("reached_target", mean >= -200.0);
    j.write(outputs.path("summary.json"));

    io::Figure fig;
    fig.title = "SAC on Pendulum-v1 (seed " + std::to_string(seed) + ")";
    io::Panel p;
    p.xlabel = "environment steps", p.ylabel = "return";
    p.series.push_back({"training episodes", ep_step, ep_return, "", false, false});
    p.series.push_back({"deterministic eval (mean)", curve_step, curve_mean, "", false, true});
    p.series.push_back({"target -200", {0.0, static_cast<double>(env_steps)}, {-200.0, -200.0}, "", true, false});
    fig.panels.push_back(p);
    io::write_svg(outputs.path("learning_curve.svg"), fig);
    outputs.publish();

    std::printf("eval_return_mean %.1f +- %.1f over %d episodes after %lld env steps, %.1f s (%s)\n", mean, stdev,
                eval_episodes, static_cast<long long>(sac.env_steps()), wall, dir.string().c_str());
    return 0;
  });
}
