// reproduce_paper: the paper's four figures and our headline numbers from one run (`bash setup.sh paper`).
// Runs train_pendulum's defaults and its --preset paper, train_rabbit's defaults, and long walks of the kept
// RABBIT policy, nominal and true-model controllers from perturbed starts; copies Fig. 1, 2b, 3 and 4 (and an
// animated learned walk) into <out>/figures and writes <out>/results.json and <out>/results.md (with the
// commit, the compiler and the wall times).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "minnorm/io/atomic_file.hpp"
#include "minnorm/io/bench.hpp"
#include "minnorm/io/cli.hpp"
#include "minnorm/io/format.hpp"
#include "minnorm/io/svg.hpp"
#include "minnorm/rabbit/model_files.hpp"
#include "minnorm_experiments/pendulum_report.hpp"
#include "minnorm_experiments/rabbit_report.hpp"
#include "minnorm_experiments/walk_report.hpp"

namespace {
using namespace minnorm;
using namespace minnorm::experiments;
namespace fs = std::filesystem;

const char* compiler() {
#if defined(__clang__)
  return "clang " __clang_version__;
#else
  return "g++ " __VERSION__;
#endif
}
io::Json report_json(const ControllerReport& c) {
  io::Json j;
  j.set("R", c.R).set("R_total", c.R_total).set("violated", c.violation_fraction);
  j.set("mean_u2", c.mean_u2).set("mean_excess", c.mean_excess);
  return j.set("stabilized", c.stabilized_fraction).set("converged", c.converged_fraction);
}
std::string md_row(const std::string& name, const ControllerReport& c) {
  char b[200];
  std::snprintf(b, sizeof b, "| %s | %.3f | %.3f | %.2f | %.4f | %.3f | %.3f | %.3f |\n", name.c_str(), c.R, c.R_total,
                c.mean_u2, c.mean_excess, c.violation_fraction, c.stabilized_fraction, c.converged_fraction);
  return b;
}
// One pendulum run: its report folder, its JSON entry and its Markdown table.
struct PendulumRun {
  PendulumResult r;
  double seconds = 0;
};
PendulumRun pendulum_run(const PendulumExperimentConfig& cfg, const fs::path& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  PendulumRun run{run_pendulum_experiment(cfg), 0};
  run.seconds = io::seconds_since(t0);
  io::OutputSet outputs(io::prepare_out_dir(dir.string()));
  write_pendulum_report(outputs, cfg, run.r);
  outputs.publish();
  return run;
}
io::Json pendulum_json(const PendulumExperimentConfig& cfg, const PendulumRun& p) {
  io::Json j = pendulum_summary(cfg, p.r);
  j.set("learned", report_json(p.r.learned)).set("oracle", report_json(p.r.oracle));
  j.set("model_only", report_json(p.r.model_only)).set("true_min_norm", report_json(p.r.true_min_norm));
  return j.set("run_wall_seconds", p.seconds);
}
std::string pendulum_md(const std::string& title, const PendulumExperimentConfig& cfg, const PendulumRun& p) {
  char head[400];
  std::snprintf(head, sizeof head,
                "### %s\n\nlearner %s, basis %s (%d parameters), dt %g, lambda %g, %.0f s of data; loss_gap %.3f; "
                "figure starts max |q - q*| %.3f %.3f %.3f %.3f rad; %.0f s wall\n\n",
                title.c_str(), cfg.learner.c_str(), cfg.basis.c_str(), p.r.num_params, cfg.dt, cfg.lambda,
                p.r.data_seconds, p.r.loss_gap, p.r.figure_max_q_deviation[0], p.r.figure_max_q_deviation[1],
                p.r.figure_max_q_deviation[2], p.r.figure_max_q_deviation[3], p.seconds);
  return head +
         std::string(
             "| controller | R | R_total | mean u^2 | mean excess | violated | stabilized | converged |\n"
             "| --- | --- | --- | --- | --- | --- | --- | --- |\n") +
         md_row("learned", p.r.learned) + md_row("oracle", p.r.oracle) + md_row("model only u_m", p.r.model_only) +
         md_row("true min-norm u*", p.r.true_min_norm) + "\n";
}
}  // namespace

int main(int argc, char** argv) {
  return io::run_app("reproduce_paper", [&] {
    std::string out = "docs", runs = "out/paper", commit = "unknown";
    int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    int walk_starts = 10, walk_steps = 1000;
    long rabbit_seed = 0;
    bool quiet = false;
    rabbit::RabbitModelFiles files;
    io::Cli cli("reproduce_paper",
                "The paper's Fig. 1, 2b, 3, 4 (SVG in <out>/figures) and our headline numbers\n"
                "(<out>/results.json and results.md) from one run; every run's full outputs in --runs.");
    cli.add("out", out, "folder of figures/ and the results files")
        .add("runs", runs, "folder of the runs' own outputs (pendulum, pendulum_paper, rabbit)")
        .add("commit", commit, "commit the results come from (recorded in the results files)")
        .add("rabbit-seed", rabbit_seed, "train_rabbit --seed of the RABBIT run", 0L, 1000000L)
        .add("walk-starts", walk_starts, "perturbed starts of the long walks", 1, 10000)
        .add("walk-steps", walk_steps, "step cap of the long walks", 1, 100000)
        .add("threads", threads, "threads (the numbers do not depend on it)", 1, 256)
        .add_switch("quiet", quiet, "no progress output");
    files.add_flags(cli);
    if (!cli.parse(argc, argv)) return 0;
    files.load();
    const fs::path dir = io::prepare_out_dir(out), run_dir = io::prepare_out_dir(runs);
    // The figures, results.json and results.md appear together at the end (each run folder on its own).
    io::OutputSet results(dir);
    const auto wall0 = std::chrono::steady_clock::now();

    // Double pendulum: our defaults (Fig. 1, 2b) and the paper's setup.
    PendulumExperimentConfig ours;
    ours.threads = threads, ours.progress = !quiet;
    PendulumExperimentConfig paper = pendulum_paper_preset();
    paper.threads = threads, paper.progress = !quiet;
    const PendulumRun p_ours = pendulum_run(ours, run_dir / "pendulum");
    const PendulumRun p_paper = pendulum_run(paper, run_dir / "pendulum_paper");

    // RABBIT: train_rabbit's defaults (Fig. 3, 4), then long walks of the kept policy and the references.
    bullet::RabbitTrainConfig tc = bullet::default_rabbit_train_config();
    tc.seed = static_cast<std::uint64_t>(rabbit_seed);
    bullet::use_model_files(tc.env, files);
    experiments::RabbitEvaluationConfig evc;
    evc.threads = threads;
    const fs::path rabbit_dir = io::prepare_out_dir((run_dir / "rabbit").string());
    io::OutputSet outputs(rabbit_dir);
    tc.best_path = outputs.path("policy.ckpt");
    SacConfig sc = bullet::rabbit_sac_config(tc.seed);
    std::printf("train_rabbit --seed %ld ...\n", rabbit_seed);
    std::fflush(stdout);
    const experiments::RabbitRun rr = experiments::run_rabbit_experiment(tc, sc, evc);
    const experiments::RabbitRunInfo info{rabbit_seed, threads,          rr.wall_seconds,
                                          rr.sac,      files.model_path, files.gait_path};
    experiments::write_rabbit_report(outputs, tc, rr.train, rr.evaluation, info);
    outputs.publish();

    bullet::WalkStudyConfig ws;
    ws.start_seeds = bullet::start_seed_range(bullet::evaluation_start_seed, walk_starts);
    ws.max_steps = walk_steps;
    ws.milestones = bullet::walk_milestones(walk_steps);
    ws.threads = threads;
    ws.env = tc.env;
    const std::vector<bullet::StudyController> cs = {
        bullet::learned_study_controller("learned", *rr.kept_actor, tc.env), bullet::nominal_study_controller(tc.env),
        bullet::true_model_study_controller(tc.env)};
    const auto w0 = std::chrono::steady_clock::now();
    const auto walks = bullet::run_walk_study(ws, cs);
    const double walk_seconds = io::seconds_since(w0);
    const auto dist = bullet::summarize_walk_study(ws, cs, walks);

    // The figures, under the paper's numbers.
    const std::pair<fs::path, const char*> figures[] = {
        {run_dir / "pendulum" / "learning_curve.svg", "fig1_pendulum_learning_curve.svg"},
        {run_dir / "pendulum" / "trajectories.svg", "fig2b_trajectories.svg"},
        {rabbit_dir / "learning_curve.svg", "fig3_rabbit_learning_curve.svg"},
        {rabbit_dir / "comparison.svg", "fig4_rabbit_tracking.svg"}};
    for (const auto& [from, name] : figures)
      fs::copy_file(from, results.path("figures/" + std::string(name)), fs::copy_options::overwrite_existing);
    // The learned walk on the x2 plant from the first evaluation start, animated (plays in a browser).
    experiments::WalkAnimation anim;
    anim.title = "learned controller, RABBIT with every mass x2 (Bullet, 1 ms)";
    experiments::write_walk_animation(results.path("figures/rabbit_walk_animation.svg"),
                                      tc.env.base_model.scaled(tc.env.plant_mass_scale), rr.evaluation.first_walk(0),
                                      anim);

    io::Json j, rabbit, long_walks;
    j.set("commit", commit).set("compiler", compiler()).set("threads", threads);
    j.set("pendulum", pendulum_json(ours, p_ours)).set("pendulum_paper_preset", pendulum_json(paper, p_paper));
    rabbit.set("seed", rabbit_seed).set("env_steps", rr.train.env_steps).set("wall_seconds", rr.wall_seconds);
    for (const auto& d : rr.evaluation.distributions) rabbit.set(d.name, bullet::distribution_json(d));
    long_walks.set("starts", walk_starts).set("steps", walk_steps).set("wall_seconds", walk_seconds);
    for (const auto& d : dist) long_walks.set(d.name, bullet::distribution_json(d));
    rabbit.set("long_walks", long_walks);
    j.set("rabbit", rabbit).set("wall_seconds", io::seconds_since(wall0));
    j.write(results.path("results.json"));

    std::string md = "# Results (written by reproduce_paper)\n\ncommit " + commit + ", " + compiler() + ", " +
                     std::to_string(threads) + " threads, " + io::short_number(io::seconds_since(wall0)) +
                     " s wall.\n\n";
    md += "## Double pendulum\n\n" + pendulum_md("Our defaults (train_pendulum)", ours, p_ours) +
          pendulum_md("The paper's setup (train_pendulum --preset paper)", paper, p_paper);
    char b[300];
    std::snprintf(b, sizeof b, "## RABBIT, every mass x2\n\ntrain_rabbit --seed %ld: %lld env steps, %.1f s wall\n\n",
                  rabbit_seed, rr.train.env_steps, rr.wall_seconds);
    md += b;
    for (const auto& d : rr.evaluation.distributions)
      md += "- final evaluation, " + bullet::distribution_line(d) + "\n";
    std::snprintf(b, sizeof b, "\nLong walks from %d perturbed starts (seeds %llu+), cap %d steps, %.0f s wall:\n\n",
                  walk_starts, static_cast<unsigned long long>(bullet::evaluation_start_seed), walk_steps,
                  walk_seconds);
    md += b;
    for (const auto& d : dist) md += "- " + bullet::distribution_line(d) + "\n";
    io::write_file_atomic(results.path("results.md"), md);
    results.publish();
    std::printf("%s", md.c_str());
    std::printf("wrote %s/figures, %s/results.json, %s/results.md\n", out.c_str(), out.c_str(), out.c_str());
    return 0;
  });
}
