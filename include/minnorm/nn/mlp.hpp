// A multilayer perceptron on batches (features x batch): hidden layer l computes
// h_l = act(LN_l(W_l h_{l-1} + b_l)) (LayerNorm optional), the output layer y = W_L h_{L-1} + b_L.
// Model / data split (Crocoddyl style): Mlp holds the widths and one flat parameter vector theta,
// MlpWorkspace holds the activations of one batch size, so forward/backward never allocate once sized.
#pragma once

#include <Eigen/Core>
#include <type_traits>
#include <vector>

#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/nn/activations.hpp"
#include "minnorm/nn/dense.hpp"
#include "minnorm/nn/layer_norm.hpp"

namespace minnorm::nn {

template <class Scalar>
using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
template <class Scalar>
using Vec = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
template <class Scalar>
using RowVec = Eigen::Matrix<Scalar, 1, Eigen::Dynamic>;

struct MlpConfig {
  std::vector<int> widths;                   // {in, hidden..., out}; at least {in, out}
  Activation activation = Activation::tanh;  // of the hidden layers; the output is linear
  bool layer_norm = false;                   // LayerNorm before each hidden activation
  double layer_norm_eps = 1e-5;              // PyTorch's default
  double output_scale = 1.0;                 // shrinks the output layer's initial weights
};

// Activations of one batch size, sized by make_workspace for the network that uses them (resized for another).
template <class Scalar>
struct MlpWorkspace {
  std::vector<Mat<Scalar>> h;     // h[l]: output of layer l (after LN + activation); last = y
  std::vector<Mat<Scalar>> xhat;  // normalized pre-activations (LayerNorm only)
  std::vector<RowVec<Scalar>> inv_std;
  std::vector<Mat<Scalar>> delta;  // backward: gradient w.r.t. layer l's output, then its pre-activation
  Mat<Scalar> dx;                  // gradient w.r.t. the input
  RowVec<Scalar> m1, m2;           // LayerNorm backward scratch
  Eigen::Index batch = -1;
  const Mat<Scalar>& output() const { return h.back(); }
};

template <class Scalar>
class Mlp {
 public:
  using MatS = Mat<Scalar>;
  using VecS = Vec<Scalar>;

  Mlp() = default;
  explicit Mlp(MlpConfig config) : config_(std::move(config)) {
    const auto& w = config_.widths;
    MINNORM_REQUIRE(w.size() >= 2, "Mlp: widths has ", w.size(), " entries, expected {in, ..., out}");
    for (int n : w) MINNORM_REQUIRE(n >= 1, "Mlp: every width must be >= 1, got ", n);
    MINNORM_REQUIRE(config_.output_scale > 0, "Mlp: output_scale is ", config_.output_scale, ", expected > 0");
    Eigen::Index off = 0;
    for (size_t l = 0; l + 1 < w.size(); ++l) {
      Layer L;
      L.in = w[l], L.out = w[l + 1];
      L.w = off, off += L.in * L.out;
      L.b = off, off += L.out;
      L.hidden = l + 2 < w.size();
      if (L.hidden && config_.layer_norm) L.gamma = off, off += L.out, L.beta = off, off += L.out;
      layers_.push_back(L);
    }
    params_ = VecS::Zero(off);
  }

  const MlpConfig& config() const { return config_; }
  int input_dim() const { return config_.widths.front(); }
  int output_dim() const { return config_.widths.back(); }
  Eigen::Index num_params() const { return params_.size(); }
  VecS& params() { return params_; }
  const VecS& params() const { return params_; }

  // PyTorch-default dense init; LayerNorm gain 1, bias 0.
  void init(Rng& rng) {
    for (size_t l = 0; l < layers_.size(); ++l) {
      const bool last = l + 1 == layers_.size();
      dense_init(W(l), b(l), rng, last ? config_.output_scale : 1.0);
      if (has_ln(l)) gamma(l).setOnes(), beta(l).setZero();
    }
  }

  // Sizes ws for this network and batch; a workspace last used by a network of other widths is resized too.
  void make_workspace(MlpWorkspace<Scalar>& ws, Eigen::Index batch) const {
    const size_t L = layers_.size();
    bool fits = ws.batch == batch && ws.h.size() == L && ws.dx.rows() == input_dim();
    for (size_t l = 0; fits && l < L; ++l)
      fits = ws.h[l].rows() == layers_[l].out && (!has_ln(l) || ws.xhat[l].rows() == layers_[l].out);
    if (fits) return;
    ws.h.resize(L), ws.xhat.resize(L), ws.inv_std.resize(L), ws.delta.resize(L);
    for (size_t l = 0; l < L; ++l) {
      ws.h[l].resize(layers_[l].out, batch);
      ws.delta[l].resize(layers_[l].out, batch);
      if (has_ln(l)) ws.xhat[l].resize(layers_[l].out, batch), ws.inv_std[l].resize(1, batch);
    }
    ws.dx.resize(input_dim(), batch);
    ws.m1.resize(1, batch), ws.m2.resize(1, batch);
    ws.batch = batch;
  }

  // Y = net(X) into ws.output(); X is input_dim x batch. Sizes the workspace on first use.
  template <class DX>
  const MatS& forward(const Eigen::MatrixBase<DX>& X, MlpWorkspace<Scalar>& ws) const {
    MINNORM_REQUIRE(X.rows() == input_dim(), "Mlp::forward: input has ", X.rows(), " rows, expected ", input_dim());
    make_workspace(ws, X.cols());
    for (size_t l = 0; l < layers_.size(); ++l) {
      if (l == 0)
        forward_layer(l, X, ws);
      else
        forward_layer(l, ws.h[l - 1], ws);
    }
    return ws.output();
  }

  // Backward of sum(dY . Y) after forward(X, ws). grad (num_params) is overwritten when
  // want_param_grad; the input gradient goes to ws.dx when want_input_grad.
  template <class DX, class DY>
  void backward(const Eigen::MatrixBase<DX>& X, const Eigen::MatrixBase<DY>& dY, MlpWorkspace<Scalar>& ws, VecS* grad,
                bool want_input_grad = false) const {
    MINNORM_REQUIRE(ws.batch == X.cols() && dY.cols() == X.cols() && dY.rows() == output_dim(), "Mlp::backward: dY is ",
                    dY.rows(), "x", dY.cols(), ", expected ", output_dim(), "x", ws.batch);
    if (grad) {
      MINNORM_REQUIRE(grad->size() == num_params(), "Mlp::backward: grad has ", grad->size(), " entries, expected ",
                      num_params());
    }
    const size_t L = layers_.size();
    ws.delta[L - 1] = dY;
    for (size_t l = L; l-- > 0;) {
      auto& d = ws.delta[l];
      if (layers_[l].hidden) {  // d holds dL/dh_l: through the activation, then LayerNorm
        activation_backward(config_.activation, ws.h[l], d, d);
        if (has_ln(l) && grad) {
          auto gg = seg(*grad, layers_[l].gamma, layers_[l].out);
          auto gb = seg(*grad, layers_[l].beta, layers_[l].out);
          layer_norm_backward(ws.xhat[l], ws.inv_std[l], gamma(l), d, d, ws.m1, ws.m2, &gg, &gb);
        } else if (has_ln(l)) {
          layer_norm_backward(ws.xhat[l], ws.inv_std[l], gamma(l), d, d, ws.m1, ws.m2, static_cast<VecS*>(nullptr),
                              static_cast<VecS*>(nullptr));
        }
      }
      if (grad) {
        if (l == 0)
          dense_backward_params(X, d, map_w(*grad, l), seg(*grad, layers_[l].b, layers_[l].out));
        else
          dense_backward_params(ws.h[l - 1], d, map_w(*grad, l), seg(*grad, layers_[l].b, layers_[l].out));
      }
      if (l > 0)
        dense_backward_input(W(l), d, ws.delta[l - 1]);
      else if (want_input_grad)
        dense_backward_input(W(l), d, ws.dx);
    }
  }

  // Views into the flat parameter vector (layer l: W is out x in).
  auto W(size_t l) { return map_w(params_, l); }
  auto W(size_t l) const { return map_w(params_, l); }
  auto b(size_t l) { return seg(params_, layers_[l].b, layers_[l].out); }
  auto b(size_t l) const { return seg(params_, layers_[l].b, layers_[l].out); }
  auto gamma(size_t l) { return seg(params_, layers_[l].gamma, layers_[l].out); }
  auto gamma(size_t l) const { return seg(params_, layers_[l].gamma, layers_[l].out); }
  auto beta(size_t l) { return seg(params_, layers_[l].beta, layers_[l].out); }
  auto beta(size_t l) const { return seg(params_, layers_[l].beta, layers_[l].out); }
  size_t num_layers() const { return layers_.size(); }
  bool has_ln(size_t l) const { return layers_[l].hidden && config_.layer_norm; }

  // Multiply-adds of one forward pass per sample (2x this is FLOPs; backward is about 2x forward).
  double macs_per_sample() const {
    double m = 0;
    for (const auto& L : layers_) m += static_cast<double>(L.in) * L.out;
    return m;
  }

 private:
  struct Layer {
    Eigen::Index in = 0, out = 0, w = 0, b = 0, gamma = -1, beta = -1;
    bool hidden = false;
  };

  template <class V>
  static auto seg(V& v, Eigen::Index off, Eigen::Index n) {
    return v.segment(off, n);
  }
  template <class V>
  auto map_w(V& v, size_t l) const {
    using M = std::conditional_t<std::is_const_v<V>, const MatS, MatS>;
    return Eigen::Map<M>(v.data() + layers_[l].w, layers_[l].out, layers_[l].in);
  }

  template <class DX>
  void forward_layer(size_t l, const Eigen::MatrixBase<DX>& X, MlpWorkspace<Scalar>& ws) const {
    if (!has_ln(l)) {
      dense_forward(W(l), b(l), X, ws.h[l]);
      if (layers_[l].hidden) activation_forward(config_.activation, ws.h[l]);
    } else {
      // Affine and activation stay separate passes: fused, Eigen cannot vectorize tanh through the
      // broadcast of gamma and beta (measured 2x slower).
      dense_forward(W(l), b(l), X, ws.xhat[l]);
      layer_norm_forward(ws.xhat[l], ws.inv_std[l], gamma(l), beta(l), ws.h[l],
                         static_cast<Scalar>(config_.layer_norm_eps));
      if (layers_[l].hidden) activation_forward(config_.activation, ws.h[l]);
    }
  }

  MlpConfig config_;
  std::vector<Layer> layers_;
  VecS params_;
};

}  // namespace minnorm::nn
