// The --model (URDF) and --gait flags every RABBIT app reads: by default the project's (or the installed)
// models/rabbit.urdf and models/rabbit_gait.txt. load() reads both; a bad file ends the app with one line
// naming file, line and element (io::ParseError: exit 2 through io::run_app). No command-line parser here:
// add_flags takes any parser with add(name, value, help) (the apps' io::Cli), so a library user need not have one.
#pragma once

#include <string>

#include "minnorm/rabbit/gait_file.hpp"
#include "minnorm/rabbit/models_dir.hpp"
#include "minnorm/rabbit/urdf_model.hpp"

namespace minnorm::rabbit {

struct RabbitModelFiles {
  std::string model_path = default_rabbit_urdf_path();
  std::string gait_path = default_rabbit_gait_path();
  RabbitDescription description{};  // set by load()
  Gait gait = published_gait();     // set by load()

  template <class Cli>
  void add_flags(Cli& cli) {
    cli.add("model", model_path, "RABBIT model, a URDF file (rabbit/urdf_model.hpp)")
        .add("gait", gait_path, "RABBIT gait file (rabbit/gait_file.hpp)");
  }
  void load() {
    description = read_rabbit_urdf(model_path);
    gait = read_gait_file(gait_path);
  }
  // The loaded model at a mass scale: what default_model(mass_scale) is for the built-in one.
  Model model(double mass_scale = 1.0) const { return description.model.scaled(mass_scale); }
};

}  // namespace minnorm::rabbit
