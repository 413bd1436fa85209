// A policy linear in its parameters with every member LinearInParameters names is scored by data_loss; built with
// MISSING_MEMBER it does not say its current theta() and must NOT compile, refused naming LinearInParameters.
#include "minnorm/loss/penalty_loss.hpp"

struct LinearGain {  // u = theta_0 x
  using State = minnorm::Vector<1>;
  using Input = minnorm::Vector<1>;
  minnorm::VectorX theta_ = minnorm::VectorX::Zero(1);
  int num_params() const { return 1; }
  minnorm::MatrixX features(const State& x) const { return x; }
  Input offset(const State&) const { return Input::Zero(); }
  Input act(const State& x, const minnorm::VectorX& theta) const { return theta(0) * x; }
  Input act(const State& x) const { return act(x, theta_); }
#ifndef MISSING_MEMBER
  const minnorm::VectorX& theta() const { return theta_; }
#endif
};

int main() {
  const std::vector<minnorm::Vector<1>> states = {minnorm::Vector<1>(0.5)};
  const double loss = minnorm::data_loss(LinearGain{}, -minnorm::VectorX::Ones(1), minnorm::detail::Hold1{},
                                         minnorm::detail::Bowl1{}, states, 10.0);
  return loss > 0 ? 0 : 1;
}
