// The learner comparison on a tiny budget: 1 and 2 threads give the same numbers; every curve point's
// loss_gap is its test-batch loss over the basis's oracle loss, minus 1, and that oracle loss is the one a
// full pendulum experiment with the same basis reports; SAC's runs are shared by both bases; the bands
// hold the median, min and max over the seeds.
#include <algorithm>

#include "check.hpp"
#include "minnorm_experiments/learner_comparison.hpp"

using namespace minnorm;
using namespace minnorm::experiments;

static LearnerComparisonConfig tiny() {
  LearnerComparisonConfig c;
  c.learners = {"pg", "ars", "sac"};
  c.seeds = 2;
  c.run.basis = "rbf", c.run.centres = 10, c.run.dt = 0.05, c.run.lambda = 10;
  c.run.epochs = 4, c.run.rollouts = 50, c.run.curve_points = 2;
  c.run.eval_states = 100, c.run.stabilize_states = 2, c.run.oracle_states = 200, c.run.test_states = 300;
  c.run.stabilize_T = 0.5, c.run.eval_control_dt = 1e-3;
  c.progress = false;
  return c;
}

int main() {
  LearnerComparisonConfig cfg = tiny();
  const LearnerComparison one = compare_learners(cfg);
  cfg.threads = 2;
  const LearnerComparison two = compare_learners(cfg);
  CHECK(one.runs.size() == 3u * 2u * 2u && two.runs.size() == one.runs.size());
  CHECK(one.oracles.size() == 2u && one.bands.size() == 6u);
  for (size_t i = 0; i < one.runs.size(); ++i) {
    const ComparisonRun &a = one.runs[i], &b = two.runs[i];
    CHECK(a.learner == b.learner && a.basis == b.basis && a.seed == b.seed);
    CHECK_MSG(a.curve.size() == 2u && b.curve.size() == a.curve.size(),
              a.learner << "/" << a.basis << ": " << a.curve.size() << " points");
    CHECK(a.env_steps == 4 * 50 && a.curve.back().data_seconds == 4 * 50 * 0.05);
    const double oracle_loss = one.oracles[a.basis == "rbf" ? 0 : 1].report.oracle_loss;
    for (size_t k = 0; k < a.curve.size() && k < b.curve.size(); ++k) {
      CHECK_MSG(a.curve[k].loss == b.curve[k].loss && a.curve[k].R_total == b.curve[k].R_total,
                a.learner << "/" << a.basis << " seed " << a.seed << ": 1 and 2 threads differ");
      CHECK(a.curve[k].loss_gap == a.curve[k].loss / oracle_loss - 1);
    }
  }
  for (size_t k = 0; k < 2; ++k) CHECK(one.oracles[k].report.oracle_loss == two.oracles[k].report.oracle_loss);
  // SAC does not use the basis: the structured runs are the rbf runs, measured against another oracle.
  for (const auto& r : one.runs) {
    if (r.learner != "sac" || r.basis != "structured") continue;
    const auto rbf = std::find_if(one.runs.begin(), one.runs.end(), [&](const ComparisonRun& q) {
      return q.learner == "sac" && q.basis == "rbf" && q.seed == r.seed;
    });
    CHECK(rbf != one.runs.end() && rbf->curve.back().loss == r.curve.back().loss);
    CHECK(rbf != one.runs.end() && rbf->curve.back().loss_gap != r.curve.back().loss_gap);
  }
  // The oracle is that of a full experiment on the same basis (another training seed): same test batch.
  PendulumExperimentConfig full = cfg.run;
  full.learner = "pg", full.basis = "structured", full.seed = 2, full.basis_seed = cfg.basis_seed,
  full.progress = false;
  const PendulumResult res = run_pendulum_experiment(full);
  CHECK_NEAR(res.oracle_loss, one.oracles[1].report.oracle_loss, 0.0);
  CHECK_NEAR(res.curve.back().loss, one.runs[3 /* pg, structured, seed 2 */].curve.back().loss, 0.0);
  for (const auto& b : one.bands) {
    CHECK(b.seeds == 2);
    for (size_t k = 0; k < b.data_seconds.size(); ++k)
      CHECK(b.R_total.min[k] <= b.R_total.median[k] && b.R_total.median[k] <= b.R_total.max[k] &&
            b.loss_gap.min[k] <= b.loss_gap.median[k] && b.loss_gap.median[k] <= b.loss_gap.max[k]);
  }
  CHECK_THROWS([] {
    LearnerComparisonConfig c = tiny();
    c.seeds = 0;
    compare_learners(c);
  }());
  return minnorm_test::report();
}
