// Must NOT compile: a policy without theta() given to data_loss, which requires LinearInParameters.
// tests/concepts/expect_compile_fail.cmake checks that the compiler refuses it naming the concept.
#include "minnorm/loss/penalty_loss.hpp"

struct LinearGain {  // u = theta_0 x, but it does not say what its current theta is
  using State = minnorm::Vector<1>;
  using Input = minnorm::Vector<1>;
  int num_params() const { return 1; }
  minnorm::MatrixX features(const State& x) const { return x; }
  Input offset(const State&) const { return Input::Zero(); }
  Input act(const State& x, const minnorm::VectorX& theta) const { return theta(0) * x; }
  Input act(const State& x) const { return Input::Zero() + 0.0 * x; }
};

int main() {
  const std::vector<minnorm::Vector<1>> states = {minnorm::Vector<1>(0.5)};
  const double loss = minnorm::data_loss(LinearGain{}, -minnorm::VectorX::Ones(1), minnorm::detail::Hold1{},
                                         minnorm::detail::Bowl1{}, states, 10.0);
  return loss > 0 ? 0 : 1;
}
