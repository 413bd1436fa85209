// Saving and loading a learned pendulum controller (include/minnorm_experiments/pendulum_controller_file.hpp). One
// description of the records (describe) serves both directions, so save and load cannot disagree.
#include "minnorm_experiments/pendulum_controller_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "minnorm/clf/mechanical_clf_terms.hpp"
#include "minnorm/io/checkpoint.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"

namespace minnorm::experiments {

namespace {

struct Writer {
  io::CheckpointWriter& w;
  void field(const char* name, std::string& s) { w.text(name, s); }
  void field(const char* name, double& v) { w.matrix(name, Matrix<1, 1>::Constant(v)); }
  void field(const char* name, int& v) { w.integer(name, v); }
  void field(const char* name, long& v) { w.integer(name, v); }
  void field(const char* name, std::uint64_t& v) { w.integer(name, static_cast<std::int64_t>(v)); }
  template <class D>
  void field(const char* name, Eigen::PlainObjectBase<D>& m) {
    w.matrix(name, m);
  }
};

struct Reader {
  io::CheckpointReader& r;
  void field(const char* name, std::string& s) { s = r.text(name); }
  void field(const char* name, double& v) {
    Matrix<1, 1> m;
    r.matrix(name, m);
    v = m(0, 0);
  }
  void field(const char* name, int& v) {
    const std::int64_t x = r.integer(name);
    if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
      r.fail("record '", name, "' = ", x, " does not fit an int");
    v = static_cast<int>(x);
  }
  void field(const char* name, long& v) { v = static_cast<long>(r.integer(name)); }
  void field(const char* name, std::uint64_t& v) { v = static_cast<std::uint64_t>(r.integer(name)); }
  template <class D>
  void field(const char* name, Eigen::PlainObjectBase<D>& m) {
    // Dynamic sizes are resized only within bounds the checksum-verified header already fixed.
    r.matrix(name, m, D::SizeAtCompileTime == Eigen::Dynamic);
  }
};

template <class A>
void describe(A& a, PendulumControllerFile& f) {
  a.field("basis", f.basis);
  a.field("centres", f.centres);
  a.field("width", f.width);
  a.field("width_spacings", f.width_spacings);
  a.field("whitening", f.whitening);
  a.field("structure_floor", f.structure_floor);
  a.field("theta", f.theta);
  a.field("clf_P", f.P);
  a.field("clf_S", f.S);
  a.field("clf_level", f.level);
  a.field("model_m1", f.model.m1), a.field("model_m2", f.model.m2), a.field("model_l1", f.model.l1);
  a.field("model_l2", f.model.l2), a.field("model_g", f.model.g);
  a.field("plant_m1", f.plant.m1), a.field("plant_m2", f.plant.m2), a.field("plant_l1", f.plant.l1);
  a.field("plant_l2", f.plant.l2), a.field("plant_g", f.plant.g);
  a.field("dt", f.dt);
  a.field("lambda", f.lambda);
  // No actuator limit (inf) is stored as 0: a checkpoint holds finite values only (io/checkpoint.hpp).
  double stored_limit = std::isinf(f.torque_limit) ? 0.0 : f.torque_limit;
  a.field("torque_limit", stored_limit);
  f.torque_limit = stored_limit == 0 ? std::numeric_limits<double>::infinity() : stored_limit;
  a.field("theta_ridge", f.theta_ridge);
  a.field("substeps", f.substeps);
  a.field("learner", f.learner);
  a.field("seed", f.seed);
  a.field("env_steps", f.env_steps);
  a.field("R", f.metrics.R);
  a.field("R_total", f.metrics.R_total);
  a.field("violation_fraction", f.metrics.violation_fraction);
  a.field("stabilized_fraction", f.metrics.stabilized_fraction);
  a.field("converged_fraction", f.metrics.converged_fraction);
  a.field("eval_states", f.eval_states);
  a.field("stabilize_states", f.stabilize_states);
}

// Version 2's records after version 1's: the controller's kind and, for "clf_terms", its parameters.
template <class A>
void describe_v2(A& a, PendulumControllerFile& f) {
  a.field("controller", f.controller);
  if (f.controller != "clf_terms") return;
  a.field("terms_centres", f.terms.centres);
  a.field("terms_width", f.terms.width);
  a.field("terms_theta", f.terms.theta);
  a.field("terms_margin", f.terms.margin);
}

// Refuses what no training run can have saved, naming the record and its value: shapes and kinds, and every
// setting within the range train_pendulum's flag for it accepts (PendulumRanges); the CLF, the model and the plant
// are the double pendulum's (the trainer has no flags for them).
void check(const io::CheckpointReader& r, const PendulumControllerFile& f) {
  using R = PendulumRanges;
  if (f.basis != "rbf" && f.basis != "structured")
    r.fail("record 'basis' is '", io::shorten(f.basis, 40), "', expected rbf or structured");
  const int K = static_cast<int>(f.centres.rows());
  if (!R::centres.contains(K))
    r.fail("record 'centres' has ", K, " centres, expected ", R::centres.lo, " to ", R::centres.hi);
  const int P = (f.basis == "rbf" ? 2 : 8) * K;
  if (f.theta.size() != P)
    r.fail("theta has ", f.theta.size(), " entries, expected ", P, " for ", K, " ", f.basis, " centres");
  const auto finite = [&](const char* what, const auto& m) {
    if (!m.allFinite()) r.fail("record '", what, "' holds a non-finite value");
  };
  finite("centres", f.centres), finite("whitening", f.whitening), finite("theta", f.theta);
  finite("clf_P", f.P), finite("clf_S", f.S);
  if (f.centres.cwiseAbs().maxCoeff() > 10) r.fail("a centre lies outside the unit ball's neighbourhood (|z| > 10)");
  const auto in = [&](const char* what, auto v, const auto& range) {
    if (!range.contains(v)) r.fail("record '", what, "' = ", v, ", expected in [", range.lo, ", ", range.hi, "]");
  };
  in("width_spacings", f.width_spacings, R::width);
  in("dt", f.dt, R::dt);
  in("lambda", f.lambda, R::lambda);
  in("theta_ridge", f.theta_ridge, R::theta_ridge);
  if (!std::isinf(f.torque_limit)) in("torque_limit", f.torque_limit, R::torque_limit);
  in("eval_states", f.eval_states, R::eval_states);
  in("stabilize_states", f.stabilize_states, R::stabilize_states);
  // The width in whitened units is the configured one times the centres' mean spacing, as the trainer computes it.
  const double spacing = RbfBasis<4>(f.whitening, f.centres, 1.0).spacing();
  const double width = f.width_spacings * spacing;
  if (!(std::abs(f.width - width) <= 1e-9 * width))
    r.fail("record 'width' = ", f.width, ", expected ", width, " (width_spacings x the spacing of ", K, " centres)");
  if (f.controller != "policy" && f.controller != "clf_terms")
    r.fail("record 'controller' is '", io::shorten(f.controller, 40), "', expected policy or clf_terms");
  if (f.controller == "clf_terms") {
    const auto& t = f.terms;
    const int k = static_cast<int>(t.centres.rows());
    if (!R::terms_centres.contains(k))
      r.fail("record 'terms_centres' has ", k, " centres, expected ", R::terms_centres.lo, " to ", R::terms_centres.hi);
    const int expect = MechanicalClfTerms<4>(RbfBasis<2>(Matrix<2, 2>::Identity(), t.centres, 1.0)).num_params();
    if (t.theta.size() != expect) r.fail("terms_theta has ", t.theta.size(), " entries, expected ", expect);
    finite("terms_centres", t.centres), finite("terms_theta", t.theta);
    if (t.centres.cwiseAbs().maxCoeff() > 100) r.fail("a terms centre lies far outside W^c (|q| > 100 rad)");
    in("terms_width", t.width, R::terms_width);
    in("terms_margin", t.margin, R::margin);
  }
  if (!(f.structure_floor >= 0 && f.structure_floor < 1e6)) r.fail("record 'structure_floor' = ", f.structure_floor);
  if (f.substeps < 1 || f.substeps > 1000) r.fail("record 'substeps' = ", f.substeps, ", expected 1 to 1000");
  if (f.env_steps < 0) r.fail("record 'env_steps' = ", f.env_steps, ", expected >= 0");
  const auto names = pendulum_learner_names();
  if (std::find(names.begin(), names.end(), f.learner) == names.end())
    r.fail("record 'learner' is '", io::shorten(f.learner, 40), "', not a pendulum learner");
  const QuadraticClf<4> clf = double_pendulum_clf();
  if (f.P != clf.P()) r.fail("record 'clf_P' is not the double pendulum's CLF (the only one this build evaluates)");
  if (f.S != clf.S()) r.fail("record 'clf_S' is not the double pendulum's CLF (the only one this build evaluates)");
  if (f.level != clf.level()) r.fail("record 'clf_level' = ", f.level, ", expected ", clf.level());
  if (f.whitening != EllipsoidSampler<4>(clf.P(), clf.level()).whitening())
    r.fail("record 'whitening' is not that of the double pendulum's region W^c");
  const auto same = [&](const char* who, const DoublePendulumParams& p, const DoublePendulumParams& want) {
    const std::pair<const char*, double> got[] = {{"m1", p.m1}, {"m2", p.m2}, {"l1", p.l1}, {"l2", p.l2}, {"g", p.g}};
    const double expect[] = {want.m1, want.m2, want.l1, want.l2, want.g};
    for (int i = 0; i < 5; ++i)
      if (got[i].second != expect[i])
        r.fail("record '", who, "_", got[i].first, "' = ", got[i].second, ", expected ", expect[i], " (the ", who,
               " train_pendulum learns for)");
  };
  same("model", f.model, DoublePendulum::half_model().params());
  same("plant", f.plant, DoublePendulum::truth().params());
}

}  // namespace

void save_pendulum_controller(const std::string& path, const PendulumControllerFile& file) {
  io::CheckpointWriter w;
  std::string format = PendulumControllerFile::format;
  int version = PendulumControllerFile::version;
  Writer a{w};
  a.field("format", format);
  a.field("format_version", version);
  PendulumControllerFile f = file;
  describe(a, f);
  describe_v2(a, f);
  w.save(path);
}

PendulumControllerFile load_pendulum_controller(const std::string& path) {
  io::CheckpointReader r(path);
  Reader a{r};
  std::string format;
  int version = 0;
  a.field("format", format);
  if (format != PendulumControllerFile::format)
    r.fail("is a '", io::shorten(format, 40), "', not a ", PendulumControllerFile::format);
  a.field("format_version", version);
  if (version != 1 && version != PendulumControllerFile::version)
    r.fail("pendulum controller version ", version, ", this build reads versions 1 and ",
           PendulumControllerFile::version);
  PendulumControllerFile f;
  describe(a, f);
  if (version >= 2) describe_v2(a, f);
  if (!r.at_end()) r.fail("has records after the last expected one");
  check(r, f);
  return f;
}

}  // namespace minnorm::experiments
