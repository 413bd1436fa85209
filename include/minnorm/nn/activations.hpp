// Element-wise activations of the MLPs and their backward passes, on batch-major matrices
// (features x batch). tanh: h = tanh(z), dz = dh (1 - h^2); relu: h = max(z, 0), dz = dh [h > 0].
// Backward passes use the stored output h only, so the pre-activation need not be kept.
#pragma once

#include <Eigen/Core>
#include <string>
#include <type_traits>

#include "minnorm/core/require.hpp"

namespace minnorm::nn {

enum class Activation { tanh, relu, identity };

inline const char* activation_name(Activation a) {
  switch (a) {
    case Activation::tanh:
      return "tanh";
    case Activation::relu:
      return "relu";
    default:
      return "identity";
  }
}

inline Activation parse_activation(const std::string& name) {
  if (name == "tanh") return Activation::tanh;
  if (name == "relu") return Activation::relu;
  MINNORM_REQUIRE(name == "identity", "unknown activation '", name, "' (tanh, relu, identity)");
  return Activation::identity;
}

// tanh in place. Eigen 3.4 vectorizes tanh for float only; for double we use
// tanh(z) = 1 - 2 / (exp(2z) + 1), which Eigen vectorizes (exp) and which saturates correctly
// (exp overflow -> 1, underflow -> -1). Its absolute error is a few ulp of 1, plenty for a network.
template <class Derived>
void tanh_inplace(Eigen::DenseBase<Derived>& z) {
  using Scalar = typename Derived::Scalar;
  if constexpr (std::is_same_v<Scalar, double>)
    z.derived().array() = Scalar(1) - Scalar(2) / ((Scalar(2) * z.derived().array()).exp() + Scalar(1));
  else
    z.derived().array() = z.derived().array().tanh();
}

// h = act(z), in place (h and z are the same matrix).
template <class Derived>
void activation_forward(Activation a, Eigen::DenseBase<Derived>& z) {
  using Scalar = typename Derived::Scalar;
  switch (a) {
    case Activation::tanh:
      tanh_inplace(z);
      break;
    case Activation::relu:
      z.derived().array() = z.derived().array().max(Scalar(0));
      break;
    case Activation::identity:
      break;
  }
}

// dz = dh * act'(z), expressed through h = act(z); dz may alias dh.
template <class DH, class DD, class DZ>
void activation_backward(Activation a, const Eigen::MatrixBase<DH>& h, const Eigen::MatrixBase<DD>& dh,
                         Eigen::MatrixBase<DZ>& dz) {
  using Scalar = typename DH::Scalar;
  switch (a) {
    case Activation::tanh:
      dz.derived().array() = dh.derived().array() * (Scalar(1) - h.derived().array().square());
      break;
    case Activation::relu:
      dz.derived().array() = (h.derived().array() > Scalar(0)).select(dh.derived().array(), Scalar(0));
      break;
    case Activation::identity:
      dz.derived() = dh.derived();
      break;
  }
}

}  // namespace minnorm::nn
