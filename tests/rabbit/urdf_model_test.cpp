// The RABBIT model from models/rabbit.urdf (rabbit/urdf_model.hpp): it equals the built-in model to 1e-12,
// also scaled (what the apps' --model feeds where they used default_model(scale)); a copy with one link's
// mass changed changes the mass matrix; values outside the physical ranges (mass or inertia 1e300 or
// 1e-300, gear, rotor, effort, lengths) are refused with file:line, element, value and range.
#include <string>

#include "check.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"
#include "minnorm/rabbit/urdf_model.hpp"

using namespace minnorm;
using namespace minnorm::rabbit;

namespace {
std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const std::size_t k = s.find(from);
  if (k == std::string::npos) {
    std::cerr << "test setup: '" << from << "' not in the file\n";
    return s;
  }
  return s.replace(k, from.size(), to);
}
// The model of a URDF text, or the error message in `error`.
Model model_of(const std::string& text, std::string& error) {
  error.clear();
  try {
    return rabbit_from_urdf(io::parse_urdf(text, "copy.urdf")).model;
  } catch (const io::ParseError& e) {
    error = e.what();
  }
  return {};
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
void check_model_near(const Model& a, const Model& b, double tol) {
  for (auto [x, y] : {std::pair{a.torso, b.torso}, {a.femur, b.femur}, {a.tibia, b.tibia}}) {
    CHECK_NEAR(x.mass, y.mass, tol);
    CHECK_NEAR(x.length, y.length, tol);
    CHECK_NEAR(x.com, y.com, tol);
    CHECK_NEAR(x.inertia, y.inertia, tol);
  }
  CHECK_NEAR(a.gear_ratio, b.gear_ratio, tol);
  CHECK_NEAR(a.rotor_inertia, b.rotor_inertia, tol);
  CHECK_NEAR(a.gravity, b.gravity, tol);
  CHECK_NEAR(a.mass_scale, b.mass_scale, tol);
  CHECK_NEAR(a.torque_limit, b.torque_limit, tol);
}
}  // namespace

int main() {
  const std::string text = io::read_text_file(default_rabbit_urdf_path());
  std::string err;
  const Model loaded = model_of(text, err);
  CHECK_MSG(err.empty(), err);
  Q q;
  q << 0.1, 0.74, 0.15, 2.45, 0.66, 2.95, 0.6;
  for (double s : {1.0, 2.0, 0.5}) {
    check_model_near(loaded.scaled(s), default_model(s), 1e-12);
    CHECK_MATRIX_NEAR(mass_matrix(loaded.scaled(s), q), mass_matrix(default_model(s), q), 1e-12);
  }
  // One link's mass doubled in the file: another plant.
  const Model heavy = model_of(replace_once(text, "<mass value=\"12.0\"/>", "<mass value=\"24.0\"/>"), err);
  CHECK_MSG(err.empty(), err);
  CHECK_NEAR(heavy.torso.mass, 24.0, 0.0);
  CHECK_NEAR(heavy.femur.mass, loaded.femur.mass, 0.0);
  CHECK((mass_matrix(heavy, q) - mass_matrix(loaded, q)).cwiseAbs().maxCoeff() > 0.1);

  // Physical ranges: each message names file:line, the element, the value and the range.
  const struct {
    std::string from, to, expect;
  } cases[] = {
      {"<mass value=\"12.0\"/>", "<mass value=\"1e300\"/>",
       "link 'torso': mass 1e+300 kg is outside the physical range [1e-06, 1000000] kg"},
      {"<mass value=\"12.0\"/>", "<mass value=\"1e-300\"/>", "link 'torso': mass 1e-300 kg is outside"},
      {"<mass value=\"12.0\"/>", "<mass value=\"-1\"/>", "link 'torso': mass -1 kg is outside"},
      {"iyy=\"1.33\"", "iyy=\"1e300\"",
       "link 'torso': iyy 1e+300 kg m^2 is outside the physical range [1e-12, 1000000]"},
      {"iyy=\"1.33\"", "iyy=\"1e-300\"", "link 'torso': iyy 1e-300 kg m^2 is outside"},
      {"ixx=\"1.33\"", "ixx=\"1e300\"", "link 'torso': ixx 1e+300 kg m^2 is outside"},
      {"length=\"0.625\"", "length=\"1e300\"",
       "link 'torso': length 1e+300 m is outside the physical range [1e-06, 1000] m"},
      {"<sphere radius=\"0.015\"/>", "<sphere radius=\"1e300\"/>",
       "link 'tibia_right': toe radius 1e+300 m is outside"},
      {"<mechanicalReduction>50<", "<mechanicalReduction>1e300<",
       "transmission 't_q1_right': mechanicalReduction 1e+300 is outside the physical range [0.001, 10000]"},
      {"<rotorInertia>3.32e-4<", "<rotorInertia>1e300<",
       "transmission 't_q1_right': rotorInertia 1e+300 kg m^2 is outside the physical range [0, 1] kg m^2"},
      {"effort=\"150\"", "effort=\"1e300\"", "joint 'q1_right': effort limit 1e+300 N m is outside"},
  };
  for (const auto& c : cases) {
    const std::string t = replace_once(text, c.from, c.to);
    model_of(t, err);
    std::cout << "  error: " << err << "\n";
    CHECK_MSG(has(err, c.expect) && err.rfind("copy.urdf:", 0) == 0, "'" << err << "' lacks '" << c.expect << "'");
  }
  return minnorm_test::report();
}
