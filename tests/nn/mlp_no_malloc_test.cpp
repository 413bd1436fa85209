// Once its workspace is sized, an MLP forward/backward and an Adam step never allocate
// (Eigen aborts on any heap allocation while set_is_malloc_allowed(false)).
#undef NDEBUG  // Eigen reports a forbidden allocation through assert: keep it in Release builds
#define EIGEN_RUNTIME_NO_MALLOC
#include "check.hpp"
#include "minnorm/nn/adam.hpp"
#include "minnorm/nn/mlp.hpp"

template <class S>
void run() {
  using namespace minnorm::nn;
  Mlp<S> net(MlpConfig{{14, 64, 64, 8}, Activation::tanh, true});
  minnorm::Rng rng(1);
  net.init(rng);
  Adam<S> opt(net.num_params());
  Mat<S> X = Mat<S>::Random(14, 256), dY = Mat<S>::Random(8, 256);
  Vec<S> grad(net.num_params());
  MlpWorkspace<S> ws;
  net.make_workspace(ws, 256);
  Eigen::internal::set_is_malloc_allowed(false);
  for (int i = 0; i < 3; ++i) {
    net.forward(X, ws);
    net.backward(X, dY, ws, &grad, true);
    opt.step(net.params(), grad);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(ws.output().allFinite() && grad.allFinite());
}

int main() {
  run<float>();
  run<double>();
  return minnorm_test::report();
}
