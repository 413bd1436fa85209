// Squashed Gaussian: log-prob equals the change-of-variables density computed directly; the
// reparameterized gradient of L = sum(R . a) + sum(c . log pi) matches finite differences in the
// parameters; clamped log std has zero gradient; same seed, same samples.
#include "minnorm/policy/squashed_gaussian.hpp"
#include "check.hpp"
#include "nn/fd.hpp"

using Eigen::MatrixXd;
using Eigen::RowVectorXd;
using Eigen::VectorXd;
using namespace minnorm;

int main() {
  SquashedGaussianConfig cfg;
  cfg.obs_dim = 3, cfg.act_dim = 2, cfg.hidden = {8, 6};
  SquashedGaussianPolicy<double> pi(cfg);
  minnorm::Rng rng(2);
  pi.init(rng);
  pi.net().params() *= 3.0;  // larger outputs so tanh saturates somewhat and the correction matters
  const int B = 6;
  MatrixXd obs(3, B);
  minnorm::fill_normal(obs, rng);
  SquashedGaussianSampleWorkspace<double> s;
  pi.sample(obs, rng, s);
  const MatrixXd eps = s.eps;

  // log pi against the direct formula log N(u) - sum log(1 - tanh(u)^2).
  {
    minnorm::nn::MlpWorkspace<double> ws;
    const MatrixXd y = pi.net().forward(obs, ws);
    for (int j = 0; j < B; ++j) {
      double lp = 0;
      for (int i = 0; i < 2; ++i) {
        const double ls = std::clamp(y(2 + i, j), -20.0, 2.0), sd = std::exp(ls);
        const double u = y(i, j) + sd * eps(i, j);
        lp += -0.5 * eps(i, j) * eps(i, j) - ls - 0.5 * std::log(2 * M_PI) - std::log(1 - std::tanh(u) * std::tanh(u));
        CHECK_NEAR(s.a(i, j), std::tanh(u), 1e-14);
      }
      CHECK_NEAR(s.log_prob(j), lp, 1e-7 * std::max(1.0, std::abs(lp)));  // the direct form loses digits near |a| = 1
    }
  }
  // Far in the tail the stable formula stays finite where log(1 - tanh^2) is -inf.
  {
    SquashedGaussianSampleWorkspace<double> t;
    pi.make_batch(t, B);
    t.eps.setConstant(50.0);
    SquashedGaussianPolicy<double> big = pi;
    big.net().params() *= 40.0;
    big.sample_with_noise(obs, t);
    CHECK(t.log_prob.allFinite());
  }

  MatrixXd R(2, B);
  RowVectorXd c(B);
  minnorm::fill_normal(R, rng);
  minnorm::fill_normal(c, rng);
  VectorXd grad(pi.net().num_params());
  pi.backward(obs, R, c, s, grad);
  auto loss = [&](const VectorXd& p) {
    SquashedGaussianPolicy<double> q = pi;
    q.net().params() = p;
    SquashedGaussianSampleWorkspace<double> t;
    q.make_batch(t, B);
    t.eps = eps;
    q.sample_with_noise(obs, t);
    return (R.array() * t.a.array()).sum() + (c.array() * t.log_prob.array()).sum();
  };
  const VectorXd fd = minnorm_test::fd_gradient(loss, pi.net().params());
  CHECK_MSG((grad - fd).cwiseAbs().maxCoeff() <= minnorm_test::fd_tolerance(fd),
            "max err " << (grad - fd).cwiseAbs().maxCoeff());

  // A clamped log std passes no gradient: push its bias far below -20.
  {
    SquashedGaussianPolicy<double> q = pi;
    const size_t last = q.net().num_layers() - 1;
    q.net().b(last)(2) = -100;
    SquashedGaussianSampleWorkspace<double> t;
    q.sample(obs, rng, t);
    CHECK((t.std_dev.row(0).array() == std::exp(-20.0)).all());
    VectorXd g(q.net().num_params());
    q.backward(obs, R, c, t, g);
    CHECK(t.d_out.row(2).cwiseAbs().maxCoeff() == 0.0);
  }

  // Determinism and deterministic mode.
  minnorm::Rng r1(5), r2(5);
  SquashedGaussianSampleWorkspace<double> s1, s2;
  pi.sample(obs, r1, s1);
  pi.sample(obs, r2, s2);
  CHECK(s1.a == s2.a && s1.log_prob == s2.log_prob);
  minnorm::nn::MlpWorkspace<double> ws;
  MatrixXd am;
  pi.mean_action(obs, ws, am);
  CHECK(am.rows() == 2 && am.cols() == B && (am.array().abs() <= 1).all());
  CHECK_THROWS(SquashedGaussianPolicy<double>(SquashedGaussianConfig{3, 0}));
  return minnorm_test::report();
}
