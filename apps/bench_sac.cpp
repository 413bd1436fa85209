// Times Soft Actor-Critic gradient steps at the RABBIT shapes (batch 256, observation 14, action 4,
// 2 x 64 tanh + LayerNorm, twin critics) in float and double, against the GEMM floor (the time of the update's
// matrix products at the GEMM rate measured here, and at a reference rate; see facts_gemm),
// and the pendulum swing-up's environment steps per second with the policy in the loop.
#include <algorithm>
#include <cstdio>

#include "minnorm/io/bench.hpp"
#include "minnorm/io/cli.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm/learn/sac_train.hpp"
#include "minnorm/systems/pendulum_swingup.hpp"

using namespace minnorm;

// Median GFLOP/s of C = A B with A 64x64, B 64x256 (the hidden layer's GEMM) in this build,
// by wall clock and by this thread's CPU time.
template <class S>
std::pair<double, double> gemm_gflops(int repeats) {
  using M = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  M A = M::Random(64, 64), B = M::Random(64, 256), C(64, 256);
  std::vector<double> wall, cpu;
  const double flop = 2.0 * 64 * 64 * 256 * 2000;
  for (int r = 0; r < repeats; ++r) {
    const auto t = io::BenchClock::now();
    const double c0 = io::thread_cpu_seconds();
    for (int i = 0; i < 2000; ++i) {
      C.noalias() = A * B;
      A(0, 0) += C(0, 0) * S(1e-30);  // keep the loop from being folded
    }
    wall.push_back(flop / io::seconds_since(t) / 1e9);
    cpu.push_back(flop / (io::thread_cpu_seconds() - c0) / 1e9);
  }
  return {median(wall), median(cpu)};
}

template <class S>
void bench_updates(const char* name, int updates, int repeats, io::Json& out) {
  SacConfig c;
  c.obs_dim = 14, c.act_dim = 4, c.hidden = {64, 64}, c.layer_norm = true, c.replay_capacity = 20000;
  Sac<S> sac(c);
  Rng rng(1);
  Eigen::VectorXd o(14), a(4), n(14);
  for (int i = 0; i < 20000; ++i) {
    fill_normal(o, rng), fill_normal(n, rng), fill_normal(a, rng, 0.5);
    sac.add_transition(o, a.cwiseMax(-1).cwiseMin(1), -standard_normal(rng) * standard_normal(rng), n, i % 50 == 0);
  }
  for (int i = 0; i < 20; ++i) sac.update(rng);
  std::vector<double> rates, cpu_rates;
  for (int r = 0; r < repeats; ++r) {
    const auto t = io::BenchClock::now();
    const double c0 = io::thread_cpu_seconds();
    for (int i = 0; i < updates; ++i) sac.update(rng);
    rates.push_back(updates / io::seconds_since(t));
    cpu_rates.push_back(updates / (io::thread_cpu_seconds() - c0));
  }
  // Median of many short repeats; the best repeat shows the rate on a quiet core (others share
  // this machine: both figures are reported).
  const double ups = median(rates), best = *std::max_element(rates.begin(), rates.end());
  const double cpu_ups = median(cpu_rates);
  const double flops = sac.flops_per_update(), gflops = ups * flops / 1e9;
  const auto [gemm, gemm_cpu] = gemm_gflops<S>(9);
  // Reference GEMM rate (GFLOP/s, 64x256x64) measured for this project with Eigen 3.4 on one core of the 2-core
  // machine kind it is developed on, -O3 -march=native; facts_floor_ms and ratio_to_facts_floor_cpu use it.
  const double facts_gemm = std::is_same_v<S, float> ? 80.0 : 40.0;
  const double floor_ms = flops / (gemm * 1e9) * 1e3, floor_cpu_ms = flops / (gemm_cpu * 1e9) * 1e3;
  const double facts_floor_ms = flops / (facts_gemm * 1e9) * 1e3;
  std::printf(
      "%-6s updates_per_s %6.0f (median wall clock; best %.0f)  ms_per_update %.3f  flops_per_update %.1f M  "
      "achieved %.1f GFLOP/s\n",
      name, ups, best, 1e3 / ups, flops / 1e6, gflops);
  std::printf("%-6s updates_per_cpu_s %6.0f (median, per second of this thread's CPU time)  achieved %.1f GFLOP/s\n",
              name, cpu_ups, cpu_ups * flops / 1e9);
  std::printf(
      "%-6s gemm_64x256x64 %.1f GFLOP/s wall, %.1f per CPU s (reference %.0f)  floor_ms %.3f (reference %.3f)  "
      "ratio_to_floor %.2f wall, %.2f CPU, %.2f vs reference floor (CPU)\n",
      name, gemm, gemm_cpu, facts_gemm, floor_cpu_ms, facts_floor_ms, (1e3 / ups) / floor_ms,
      (1e3 / cpu_ups) / floor_cpu_ms, (1e3 / cpu_ups) / facts_floor_ms);
  io::Json j;
  j.set("updates_per_s", ups)
      .set("updates_per_s_best", best)
      .set("updates_per_cpu_s", cpu_ups)
      .set("ms_per_update", 1e3 / ups)
      .set("flops_per_update", flops);
  j.set("gflops", gflops).set("gemm_gflops", gemm).set("gemm_gflops_cpu", gemm_cpu);
  j.set("gemm_floor_ms", floor_ms).set("ratio_to_gemm_floor", (1e3 / ups) / floor_ms);
  j.set("ratio_to_gemm_floor_cpu", (1e3 / cpu_ups) / floor_cpu_ms);
  j.set("facts_floor_ms", facts_floor_ms).set("ratio_to_facts_floor_cpu", (1e3 / cpu_ups) / facts_floor_ms);
  out.set(name, j);
}

int main(int argc, char** argv) {
  return io::run_app("bench_sac", [&] {
    int updates = 100, repeats = 21;
    long env_steps = 20000;
    std::string json_path, scalar = "both";
    io::Cli cli("bench_sac", "Times SAC updates (batch 256, obs 14, act 4, 2x64 tanh + LayerNorm, twin Q).");
    cli.add("updates", updates, "updates per timed repeat", 1, 1'000'000)
        .add("repeats", repeats, "timed repeats (the median is reported)", 1, 1000)
        .add("env-steps", env_steps, "swing-up steps timed with the policy in the loop", 1L, 100'000'000L)
        .add("scalar", scalar, "which scalar types to time", {"both", "float", "double"})
        .add("json", json_path, "also write the figures to this JSON file (empty: no file)");
    if (!cli.parse(argc, argv)) return 0;
    if (!json_path.empty()) io::prepare_out_file(json_path, "json");  // a bad path fails now, not after the run
    std::printf("one thread, batch 256, obs 14, act 4, hidden 2x64 tanh + LayerNorm, twin Q, Adam\n");
    io::Json out;
    if (scalar != "double") bench_updates<float>("float", updates, repeats, out);
    if (scalar != "float") bench_updates<double>("double", updates, repeats, out);

    // Swing-up with the (untrained) stochastic policy acting at every step, no learning.
    SacConfig c;
    c.obs_dim = 3, c.act_dim = 1;
    Sac<float> sac(c);
    PendulumSwingup env;
    Rng rng(2);
    auto obs = env.reset(rng);
    const auto t = io::BenchClock::now();
    double sum = 0;
    for (long i = 0; i < env_steps; ++i) {
      const auto r = env.step(PendulumSwingup::Action(sac.act(obs, rng)(0)));
      sum += r.reward;
      obs = r.truncated ? env.reset(rng) : r.observation;
    }
    const double sps = static_cast<double>(env_steps) / io::seconds_since(t);
    std::printf("swingup env_steps_per_s %.0f with the policy in the loop (return sum %.0f)\n", sps, sum);
    io::Json sw;
    sw.set("env_steps_per_s", sps);
    out.set("swingup", sw);
    if (!json_path.empty()) out.write(json_path);
    return 0;
  });
}
