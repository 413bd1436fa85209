// A tanh-squashed Gaussian policy (Haarnoja et al. 2018, appendix C): an MLP maps an observation to
// (mu, log_std), log_std clamped to [min, max]; u = mu + std . eps, eps ~ N(0, I), a = tanh(u), and
// log pi(a) = sum log N(u; mu, std) - sum 2 (log 2 - u - softplus(-2u)), from the pre-tanh u (stable).
// The reparameterized gradient of any L(a, log pi) flows back to (mu, log_std) and the MLP parameters.
#pragma once

#include <cmath>
#include <numbers>

#include "minnorm/core/random.hpp"
#include "minnorm/nn/mlp.hpp"

namespace minnorm {

template <class Scalar>
using Mat = nn::Mat<Scalar>;
template <class Scalar>
using Vec = nn::Vec<Scalar>;
template <class Scalar>
using RowVec = nn::RowVec<Scalar>;

struct SquashedGaussianConfig {
  int obs_dim = 1, act_dim = 1;
  std::vector<int> hidden = {64, 64};
  nn::Activation activation = nn::Activation::tanh;
  bool layer_norm = true;
  double log_std_min = -20, log_std_max = 2;  // SB3's clamp
  double output_scale = 1.0;                  // < 1 starts the mean (and log std) near zero
};

// Everything one batch of samples needs, sized once; reuse it so sampling never allocates.
template <class Scalar>
struct SquashedGaussianSampleWorkspace {
  nn::MlpWorkspace<Scalar> net;
  Mat<Scalar> eps, u, a, std_dev, d_out;  // act_dim x B (d_out: 2 act_dim x B)
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> clamped;
  RowVec<Scalar> log_prob;  // 1 x B
};

// What one caller needs to evaluate tanh(mu) of one observation. The policy is only read, so callers on
// several threads share one policy and each brings its own of these. Heap (Eigen-aligned) storage only:
// a stack buffer of another alignment would change Eigen's packet/scalar split and so the last bits.
template <class Scalar>
struct SquashedGaussianEvalWorkspace {
  nn::MlpWorkspace<Scalar> net;
  Mat<Scalar> obs, a;  // obs_dim x 1, act_dim x 1
};

template <class Scalar>
class SquashedGaussianPolicy {
 public:
  using MatS = Mat<Scalar>;
  using VecS = Vec<Scalar>;

  SquashedGaussianPolicy() = default;
  explicit SquashedGaussianPolicy(SquashedGaussianConfig config) : config_(std::move(config)) {
    MINNORM_REQUIRE(config_.obs_dim >= 1 && config_.act_dim >= 1, "SquashedGaussianPolicy: obs_dim ", config_.obs_dim,
                    ", act_dim ", config_.act_dim, ", expected >= 1");
    MINNORM_REQUIRE(config_.log_std_min < config_.log_std_max, "SquashedGaussianPolicy: log_std_min ",
                    config_.log_std_min, " >= log_std_max ", config_.log_std_max);
    nn::MlpConfig c;
    c.widths.push_back(config_.obs_dim);
    for (int h : config_.hidden) c.widths.push_back(h);
    c.widths.push_back(2 * config_.act_dim);
    c.activation = config_.activation;
    c.layer_norm = config_.layer_norm;
    c.output_scale = config_.output_scale;
    net_ = nn::Mlp<Scalar>(c);
  }

  void init(Rng& rng) { net_.init(rng); }
  const SquashedGaussianConfig& config() const { return config_; }
  int obs_dim() const { return config_.obs_dim; }
  int act_dim() const { return config_.act_dim; }
  nn::Mlp<Scalar>& net() { return net_; }
  const nn::Mlp<Scalar>& net() const { return net_; }

  void make_batch(SquashedGaussianSampleWorkspace<Scalar>& s, Eigen::Index B) const {
    const int m = act_dim();
    net_.make_workspace(s.net, B);
    if (s.eps.cols() == B && s.eps.rows() == m) return;
    s.eps.resize(m, B), s.u.resize(m, B), s.a.resize(m, B), s.std_dev.resize(m, B), s.d_out.resize(2 * m, B);
    s.clamped.resize(m, B), s.log_prob.resize(1, B);
  }

  // Draws eps from rng, then as sample_with_noise. obs: obs_dim x B.
  template <class DO>
  void sample(const Eigen::MatrixBase<DO>& obs, Rng& rng, SquashedGaussianSampleWorkspace<Scalar>& s) const {
    make_batch(s, obs.cols());
    fill_noise(s.eps, rng);
    sample_with_noise(obs, s);
  }

  // Standard normal noise by Box-Muller, both outputs of each pair (half the log/sqrt/cos of
  // core/random.hpp's one-per-call standard_normal); column-major order, reproducible from rng.
  static void fill_noise(MatS& eps, Rng& rng) {
    Scalar* e = eps.data();
    const Eigen::Index n = eps.size();
    for (Eigen::Index k = 0; k + 1 < n; k += 2) {
      double u1 = uniform01(rng);
      while (u1 <= 0.0) u1 = uniform01(rng);
      const double r = std::sqrt(-2.0 * std::log(u1)), phi = 2.0 * std::numbers::pi * uniform01(rng);
      e[k] = static_cast<Scalar>(r * std::cos(phi));
      e[k + 1] = static_cast<Scalar>(r * std::sin(phi));
    }
    if (n % 2 == 1) e[n - 1] = static_cast<Scalar>(standard_normal(rng));
  }

  // With s.eps already set: s.u, s.a = tanh(u), s.log_prob.
  template <class DO>
  void sample_with_noise(const Eigen::MatrixBase<DO>& obs, SquashedGaussianSampleWorkspace<Scalar>& s) const {
    const int m = act_dim();
    MINNORM_REQUIRE(s.eps.rows() == m && s.eps.cols() == obs.cols(), "SquashedGaussianPolicy: noise is ", s.eps.rows(),
                    "x", s.eps.cols(), ", expected ", m, "x", obs.cols());
    make_batch(s, obs.cols());
    const MatS& y = net_.forward(obs, s.net);
    const auto lo = static_cast<Scalar>(config_.log_std_min), hi = static_cast<Scalar>(config_.log_std_max);
    const auto raw = y.bottomRows(m).array();
    s.clamped = raw < lo || raw > hi;
    s.std_dev.array() = raw.max(lo).min(hi).exp();
    s.u.array() = y.topRows(m).array() + s.std_dev.array() * s.eps.array();
    s.a.array() = s.u.array().tanh();
    // log N(u; mu, std) = -eps^2/2 - log std - log(2 pi)/2; tanh correction from u (softplus stable form).
    const Scalar half_log_2pi = static_cast<Scalar>(0.5 * std::log(2 * std::numbers::pi));
    const Scalar log2 = static_cast<Scalar>(std::numbers::ln2);
    // softplus(x) = max(x, 0) + log(1 + exp(-|x|)); log rather than log1p because Eigen vectorizes
    // it (log1p is scalar); the absolute error is below one ulp of 1, harmless in a sum of logs.
    const auto x = Scalar(-2) * s.u.array();
    const auto softplus = x.max(Scalar(0)) + (Scalar(1) + (-x.abs()).exp()).log();
    s.log_prob = (Scalar(-0.5) * s.eps.array().square() - s.std_dev.array().log() - half_log_2pi -
                  Scalar(2) * (log2 - s.u.array() - softplus))
                     .colwise()
                     .sum();
  }

  // Given dL/da (act_dim x B) and dL/dlog_pi (1 x B) at the last sample(obs, s): the parameter
  // gradient (overwritten) by the reparameterization u = mu + std eps.
  // d log pi / du = 2 a (from the tanh correction), d log pi / d log_std = -1 at fixed eps.
  template <class DO, class DA, class DL>
  void backward(const Eigen::MatrixBase<DO>& obs, const Eigen::MatrixBase<DA>& d_a,
                const Eigen::MatrixBase<DL>& d_log_prob, SquashedGaussianSampleWorkspace<Scalar>& s, VecS& grad) const {
    const int m = act_dim();
    auto d_mu = s.d_out.topRows(m);
    auto d_log_std = s.d_out.bottomRows(m);
    d_mu.array() = d_a.derived().array() * (Scalar(1) - s.a.array().square()) +
                   Scalar(2) * s.a.array() * d_log_prob.derived().array().replicate(m, 1);
    d_log_std.array() = d_mu.array() * s.std_dev.array() * s.eps.array() - d_log_prob.derived().array().replicate(m, 1);
    d_log_std.array() = s.clamped.select(Scalar(0), d_log_std.array());  // clamp has zero slope
    net_.backward(obs, s.d_out, s.net, &grad);
  }

  // Evaluation action tanh(mu), for a batch of observations (act_dim x B into out).
  template <class DO>
  void mean_action(const Eigen::MatrixBase<DO>& obs, nn::MlpWorkspace<Scalar>& ws, MatS& out) const {
    const MatS& y = net_.forward(obs, ws);
    out = y.topRows(act_dim()).array().tanh();
  }
  // tanh(mu(x)) of one observation x (any Eigen vector of obs_dim entries, cast to Scalar), in the
  // caller's workspace; returns ws.a (act_dim x 1), valid until ws is used again.
  template <class DX>
  const MatS& mean_action(const Eigen::MatrixBase<DX>& x, SquashedGaussianEvalWorkspace<Scalar>& ws) const {
    MINNORM_REQUIRE(x.size() == obs_dim(), "SquashedGaussianPolicy: observation has ", x.size(), " entries, expected ",
                    obs_dim());
    ws.obs.resize(obs_dim(), 1);
    ws.obs.col(0) = x.template cast<Scalar>();
    mean_action(ws.obs, ws.net, ws.a);
    return ws.a;
  }

 private:
  SquashedGaussianConfig config_;
  nn::Mlp<Scalar> net_;
};

}  // namespace minnorm
