// bench_rabbit: how fast the Bullet RABBIT plant runs with the nominal controller in the loop (1 ms
// control periods per second, real-time factor), the plant alone (recorded torques replayed), and one
// controller evaluation (closed form and torque-bounded); medians of repeats, written to summary.json.
#include <cstdio>
#include <vector>

#include "minnorm/io/bench.hpp"
#include "minnorm/io/cli.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm/rabbit/controllers.hpp"
#include "minnorm/rabbit/model_files.hpp"
#include "minnorm_bullet/walk.hpp"

int main(int argc, char** argv) {
  using namespace minnorm;
  using rabbit::Q;
  using rabbit::U;
  return io::run_app("bench_rabbit", [&] {
    int periods = 10000, repeats = 5, iterations = bullet::RabbitPlantConfig{}.solver_iterations,
        substeps = bullet::RabbitPlantConfig{}.substeps;
    double torque_limit = 150;
    std::string out = "out/bench_rabbit";
    rabbit::RabbitModelFiles files;
    io::Cli cli("bench_rabbit", "Speed of the Bullet RABBIT plant with the nominal min-norm controller in the loop.");
    cli.add("periods", periods, "1 ms control periods per repeat", 100, 10000000)
        .add("repeats", repeats, "repeats (medians are reported)", 1, 1000)
        .add("iterations", iterations, "Bullet solver iterations", 1, 1000)
        .add("substeps", substeps, "Bullet steps per period", 1, 100)
        .add("torque-limit", torque_limit, "bound of the controller in the loop, N m (0 = closed form)", 0.0, 1e4)
        .add("out", out, "output directory");
    files.add_flags(cli);
    if (!cli.parse(argc, argv)) return 0;
    files.load();
    const auto dir = io::prepare_out_dir(out);
    io::OutputSet outputs(dir);  // clears what a killed run left; summary.json appears at publish()

    const rabbit::Model model = files.model();
    const rabbit::Gait gait = files.gait;
    rabbit::ControllerConfig cc_free, cc_bounded;
    cc_bounded.torque_limit = model.torque_box(150);
    const rabbit::RabbitController closed_form(model, gait, cc_free), bounded(model, gait, cc_bounded);
    const rabbit::RabbitController& in_loop = torque_limit > 0 ? bounded : closed_form;
    bullet::RabbitPlantConfig pc;
    pc.gait = gait;
    pc.toe_radius = files.description.toe_radius;
    pc.solver_iterations = iterations;
    pc.substeps = substeps;
    bullet::RabbitPlant plant(model, pc);

    // Closed loop: controller + plant, restarting from the gait's start on a fall.
    std::vector<Q> qs, vs;
    std::vector<U> us;
    std::vector<double> loop_rate, loop_cpu_rate;
    int falls = 0;
    for (int rep = 0; rep < repeats; ++rep) {
      plant.set_state(gait.q0, gait.dq0);
      const bool keep = rep == 0;
      const double c0 = io::thread_cpu_seconds();
      const auto t0 = io::BenchClock::now();
      for (int k = 0; k < periods; ++k) {
        const U u = in_loop.act(plant.q(), plant.qdot());
        if (keep) qs.push_back(plant.q()), vs.push_back(plant.qdot()), us.push_back(u);
        if (plant.step(u).fell) {
          ++falls;
          plant.set_state(gait.q0, gait.dq0);
        }
      }
      loop_rate.push_back(periods / io::seconds_since(t0));
      loop_cpu_rate.push_back(periods / (io::thread_cpu_seconds() - c0));
    }
    // Plant alone: replay the recorded torques from the same start (the walk is deterministic).
    std::vector<double> plant_rate, plant_cpu_rate;
    for (int rep = 0; rep < repeats; ++rep) {
      plant.set_state(gait.q0, gait.dq0);
      const double c0 = io::thread_cpu_seconds();
      const auto t0 = io::BenchClock::now();
      for (int k = 0; k < periods; ++k)
        if (plant.step(us[static_cast<size_t>(k)]).fell) plant.set_state(gait.q0, gait.dq0);
      plant_rate.push_back(periods / io::seconds_since(t0));
      plant_cpu_rate.push_back(periods / (io::thread_cpu_seconds() - c0));
    }
    // One controller evaluation over the recorded states, in microseconds.
    const auto time_controller = [&](const rabbit::RabbitController& c) {
      size_t k = 0;
      const auto act = [&] {
        io::do_not_optimize(c.act(qs[k], vs[k]));
        k = (k + 1) % qs.size();
      };
      return 1e6 * io::median_seconds_per_call(act, static_cast<int>(qs.size()), repeats);
    };
    const double t_closed = time_controller(closed_form), t_bounded = time_controller(bounded);
    const double loop = median(loop_rate), alone = median(plant_rate);
    const double plant_us = 1e6 / alone, loop_us = 1e6 / loop;

    io::Json j;
    j.set("periods", periods).set("repeats", repeats).set("solver_iterations", iterations).set("substeps", substeps);
    j.set("torque_limit", torque_limit).set("falls", falls);
    j.set("steps_per_second_with_controller", loop).set("real_time_factor", loop * bullet::RabbitPlant::dt);
    j.set("steps_per_second_plant_only", alone).set("plant_us_per_step", plant_us).set("loop_us_per_step", loop_us);
    j.set("steps_per_cpu_second_with_controller", median(loop_cpu_rate))
        .set("steps_per_cpu_second_plant_only", median(plant_cpu_rate));
    j.set("controller_us_closed_form", t_closed).set("controller_us_bounded", t_bounded);
    j.write(outputs.path("summary.json"));
    outputs.publish();
    std::printf("plant + controller (%s): %.0f steps/s (1 ms each; real-time factor %.1f), %.1f us per step\n",
                torque_limit > 0 ? "bounded" : "closed form", loop, loop * bullet::RabbitPlant::dt, loop_us);
    std::printf(
        "per CPU second of this thread (what the machine's other jobs do not inflate): %.0f with the "
        "controller, %.0f plant alone\n",
        median(loop_cpu_rate), median(plant_cpu_rate));
    std::printf("plant alone (%d substeps, %d iterations): %.0f steps/s, %.1f us per step\n", substeps, iterations,
                alone, plant_us);
    std::printf("one nominal controller evaluation: %.2f us closed form, %.2f us torque-bounded (150 N m)\n", t_closed,
                t_bounded);
    std::printf("medians of %d repeats of %d steps; %d falls restarted; wrote %s\n", repeats, periods, falls,
                out.c_str());
    return 0;
  });
}
