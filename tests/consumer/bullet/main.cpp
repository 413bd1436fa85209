// A user's program on the installed minnorm::bullet: read the installed RABBIT model and gait (the default
// paths, which must be the installed share/minnorm/models), walk the nominal min-norm controller on the nominal
// Bullet plant for three steps, and exit 0 only if it took them without falling, moving forward.
#include <minnorm/rabbit/controllers.hpp>
#include <minnorm/rabbit/model_files.hpp>
#include <minnorm_bullet/walk.hpp>

#include <cstdio>
#include <string>

using namespace minnorm;

int main() {
  rabbit::RabbitModelFiles files;
  if (files.model_path.find("share/minnorm/models") == std::string::npos) {
    std::printf("default model path %s is not the installed one\n", files.model_path.c_str());
    return 1;
  }
  files.load();
  const rabbit::Model model = files.model(1.0);
  rabbit::ControllerConfig cc;
  cc.torque_limit = 150;  // the bound of public RABBIT controller code
  const rabbit::RabbitController ctrl(model, files.gait, cc);
  bullet::RabbitPlant plant(model);
  plant.set_state(files.gait.q0, files.gait.dq0);
  bullet::WalkConfig wc;
  wc.max_steps = 3;
  const auto r = bullet::walk(
      plant, [&](const rabbit::Q& q, const rabbit::Q& v) { return ctrl.act(q, v); }, files.gait, ctrl.clf(), wc);
  std::printf("walked %d steps, %.2f m in %.2f s (%s)\n", r.steps_walked, r.distance, r.sim_seconds,
              r.fell ? r.fall_reason.c_str() : "no fall");
  // The gait's step is 0.361 m: three steps cover about 1.1 m.
  return r.steps_walked == 3 && !r.fell && r.distance > 0.8 ? 0 : 1;
}
