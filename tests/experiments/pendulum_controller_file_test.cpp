// The learned pendulum controller as a file: a save/load round trip keeps every record bit for bit; a truncated,
// corrupt, foreign, wrong-version or inconsistent file (valid checksum, but a NaN weight, an absurd mass, a theta of
// the wrong length) is refused with a message saying what is wrong.
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <functional>

#include "check.hpp"
#include "minnorm/clf/mechanical_clf_terms.hpp"
#include "minnorm/io/checkpoint.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"
#include "minnorm_experiments/pendulum_controller_file.hpp"

using namespace minnorm;
using namespace minnorm::experiments;
namespace fs = std::filesystem;

static std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::CheckpointError& e) {
    return e.what();
  }
  return "";
}
static std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}
static void dump(const std::string& p, const std::string& s) {
  std::ofstream f(p, std::ios::binary);
  f << s;
}
static bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A file a training run could have saved: the double pendulum's CLF, region, model and plant; settings in range.
static PendulumControllerFile sample() {
  PendulumControllerFile f;
  const QuadraticClf<4> clf = double_pendulum_clf();
  f.basis = "structured";
  f.centres = Eigen::Matrix<double, Eigen::Dynamic, 4>::Random(5, 4) * 0.5;
  f.whitening = EllipsoidSampler<4>(clf.P(), clf.level()).whitening();
  f.width_spacings = 1.5, f.width = 1.5 * RbfBasis<4>(f.whitening, f.centres, 1.0).spacing();
  f.structure_floor = 1e-3;
  f.theta = VectorX::Random(40);
  f.P = clf.P(), f.S = clf.S(), f.level = clf.level();
  f.model = DoublePendulum::half_model().params(), f.plant = DoublePendulum::truth().params();
  f.dt = 0.001, f.lambda = 1e4, f.torque_limit = std::numeric_limits<double>::infinity(), f.theta_ridge = 1e-5;
  f.substeps = 10;
  f.learner = "fit", f.seed = 7, f.env_steps = 60000;
  f.metrics = {1.5, 0.8, 0.007, 1.0, 0.99};
  f.eval_states = 1000, f.stabilize_states = 200;
  return f;
}

int main() {
  const fs::path dir = fs::temp_directory_path() / ("minnorm_pcf_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "policy.ckpt").string();
  const PendulumControllerFile f = sample();
  save_pendulum_controller(path, f);
  {
    const PendulumControllerFile g = load_pendulum_controller(path);
    CHECK(g.basis == f.basis && g.centres == f.centres && g.theta == f.theta && g.whitening == f.whitening);
    CHECK(g.width == f.width && g.structure_floor == f.structure_floor && g.P == f.P && g.level == f.level);
    CHECK(g.model.m1 == 0.5 && g.plant.l2 == 1 && g.dt == f.dt && g.lambda == f.lambda);
    CHECK(g.torque_limit == f.torque_limit && g.theta_ridge == f.theta_ridge && g.substeps == 10);
    CHECK(g.learner == "fit" && g.seed == 7 && g.env_steps == 60000);
    CHECK(g.metrics.R_total == 0.8 && g.metrics.converged_fraction == 0.99 && g.stabilize_states == 200);
  }
  const std::string good = slurp(path);
  dump(path, good.substr(0, good.size() / 2));
  CHECK(contains(error_of([&] { load_pendulum_controller(path); }), "truncated"));
  std::string bad = good;
  bad[good.size() / 3] ^= 0x01;
  dump(path, bad);
  CHECK(contains(error_of([&] { load_pendulum_controller(path); }), "corrupt"));
  CHECK(!error_of([&] { load_pendulum_controller(dir.string()); }).empty());  // a directory
  CHECK(contains(error_of([&] { load_pendulum_controller((dir / "missing").string()); }), "cannot open"));
  {
    // Another file in the same container: refused by its format name.
    io::CheckpointWriter w;
    w.text("format", "minnorm sac checkpoint");
    w.save(path);
    CHECK(contains(error_of([&] { load_pendulum_controller(path); }), "not a minnorm pendulum controller"));
  }
  {
    io::CheckpointWriter w;
    w.text("format", PendulumControllerFile::format);
    w.integer("format_version", 99);
    w.save(path);
    CHECK(contains(error_of([&] { load_pendulum_controller(path); }), "version 99"));
  }
  // Valid checksums, contents no controller can have.
  const auto refused = [&](PendulumControllerFile g, const std::string& what) {
    save_pendulum_controller(path, g);
    const std::string e = error_of([&] { load_pendulum_controller(path); });
    CHECK_MSG(contains(e, what), "expected '" << what << "' in: " << e);
  };
  PendulumControllerFile g = sample();
  g.theta(3) = std::nan("");
  refused(g, "record 'theta' entry (3, 0) is nan");  // the checkpoint reader refuses it first
  g = sample();
  g.theta.conservativeResize(39);
  refused(g, "theta has 39 entries, expected 40");
  g = sample();
  g.plant.m1 = 1e300;
  refused(g, "record 'plant_m1' entry (0, 0) is 1e+300");
  g = sample();
  g.plant.m1 = 1e7;  // finite and within the checkpoint's bound, but no pendulum
  refused(g, "record 'plant_m1' = 1e+07, expected 1");
  g = sample();
  g.basis = "wavelets";
  refused(g, "record 'basis' is 'wavelets'");
  g = sample();
  g.dt = -1;
  refused(g, "'dt' = -1");
  {
    // A controller of learned CLF terms (version 2 records): round trip, and its records checked.
    PendulumControllerFile t = sample();
    t.learner = "terms", t.controller = "clf_terms";
    t.terms.centres = Eigen::Matrix<double, Eigen::Dynamic, 2>::Random(3, 2);
    t.terms.width = 0.5, t.terms.margin = 0.25;
    t.terms.theta = VectorX::Random(3 * (2 * 7 + 4));  // per centre: 2 x (2 + 2 + 3) for a, 2 x 2 for b
    save_pendulum_controller(path, t);
    const PendulumControllerFile u = load_pendulum_controller(path);
    CHECK(u.controller == "clf_terms" && u.terms.centres == t.terms.centres && u.terms.theta == t.terms.theta);
    CHECK(u.terms.width == 0.5 && u.terms.margin == 0.25 && u.theta == t.theta);
    PendulumControllerFile w = t;
    w.terms.theta.conservativeResize(50);
    refused(w, "terms_theta has 50 entries, expected 54");
    w = t;
    w.terms.width = 0;
    refused(w, "'terms_width' = 0");
    w = t;
    w.controller = "lookup";
    refused(w, "record 'controller' is 'lookup'");
  }
  // Every setting within the range of the trainer's flag for it (valid checksums: these used to be accepted
  // and then exhaust memory, evaluate nothing, or end in a non-finite value).
  const auto setting = [&](const std::function<void(PendulumControllerFile&)>& change, const std::string& what) {
    PendulumControllerFile h = sample();
    change(h);
    refused(h, what);
  };
  setting([](auto& h) { h.eval_states = 2000000000; }, "record 'eval_states' = 2000000000, expected in [10, 1000000]");
  setting([](auto& h) { h.eval_states = -1; }, "record 'eval_states' = -1");
  setting([](auto& h) { h.eval_states = 0; }, "record 'eval_states' = 0");
  setting([](auto& h) { h.stabilize_states = 100000000; }, "record 'stabilize_states' = 100000000");
  setting([](auto& h) { h.stabilize_states = 0; }, "record 'stabilize_states' = 0, expected in [1, 100000]");
  setting([](auto& h) { h.plant.l1 = 0.0039; }, "record 'plant_l1' = 0.0039, expected 1");
  setting([](auto& h) { h.model.g = 1; }, "record 'model_g' = 1, expected 9.81");
  setting([](auto& h) { h.dt = 10; }, "record 'dt' = 10, expected in [0.0001, 1]");
  setting([](auto& h) { h.width = 1e-300; }, "record 'width' = 1e-300, expected");
  setting([](auto& h) { h.width_spacings = 1e-300; }, "record 'width_spacings' = 1e-300");
  setting([](auto& h) { h.lambda = 1e9; }, "record 'lambda' = 1e+09");
  setting([](auto& h) { h.torque_limit = 1e-9; }, "record 'torque_limit' = 1e-09");
  setting([](auto& h) { h.learner = "sgd"; }, "record 'learner' is 'sgd'");
  setting([](auto& h) { h.env_steps = -5; }, "record 'env_steps' = -5");
  setting([](auto& h) { h.level = 3; }, "record 'clf_level' = 3");
  setting([](auto& h) { h.P(0, 0) += 1; }, "record 'clf_P' is not the double pendulum's CLF");
  setting([](auto& h) { h.whitening *= 2; }, "record 'whitening'");
  {
    // 100,000 centres (the trainer's flag stops at 20,000): refused by the count, before any work on them.
    PendulumControllerFile h = sample();
    h.basis = "rbf";
    h.centres = Eigen::Matrix<double, Eigen::Dynamic, 4>::Zero(100000, 4);
    h.theta = VectorX::Zero(200000);
    refused(h, "record 'centres' has 100000 centres, expected 1 to 20000");
  }
  {
    PendulumControllerFile h = sample();
    h.controller = "clf_terms";
    h.terms.centres = Eigen::Matrix<double, Eigen::Dynamic, 2>::Zero(4, 2);
    h.terms.width = 1e-300;
    h.terms.theta =
        VectorX::Zero(MechanicalClfTerms<4>(RbfBasis<2>(Matrix<2, 2>::Identity(), h.terms.centres, 1.0)).num_params());
    refused(h, "record 'terms_width' = 1e-300, expected in [0.001, 100]");
  }
  {
    // The sample itself loads (the cases above fail for their own reason).
    save_pendulum_controller(path, sample());
    CHECK(error_of([&] { load_pendulum_controller(path); }).empty());
  }
  fs::remove_all(dir);
  return minnorm_test::report();
}
