// Replay buffer: a ring that keeps the newest `capacity` transitions, samples only stored ones,
// uniformly, reproducibly from a seed, and without allocating once the batch is sized.
#undef NDEBUG  // Eigen reports a forbidden allocation through assert: keep it in Release builds
#define EIGEN_RUNTIME_NO_MALLOC
#include "minnorm/learn/replay_buffer.hpp"
#include "check.hpp"

using Eigen::VectorXd;

int main() {
  minnorm::ReplayBuffer<float> buf(2, 1, 5);
  CHECK(buf.size() == 0);
  minnorm::Rng rng(1);
  minnorm::TransitionBatch<float> b;
  CHECK_THROWS(buf.sample(4, rng, b));
  for (int i = 0; i < 8; ++i) {
    VectorXd o(2), n(2), a(1);
    o << i, -i;
    n << i + 1, -i - 1;
    a << 0.1 * i;
    buf.add(o, a, static_cast<double>(i), n, i % 3 == 0);
  }
  CHECK(buf.size() == 5 && buf.head() == 3);
  // Only transitions 3..7 remain; every field of a sample belongs to one transition.
  buf.sample(1000, rng, b);
  int counts[8] = {};
  bool consistent = true;
  for (int j = 0; j < 1000; ++j) {
    const int i = static_cast<int>(b.reward(j));
    ++counts[i];
    consistent = consistent && b.obs(0, j) == i && b.obs(1, j) == -i && b.next_obs(0, j) == i + 1 &&
                 std::abs(b.action(0, j) - 0.1f * i) < 1e-6f && b.terminated(j) == (i % 3 == 0 ? 1.0f : 0.0f);
  }
  CHECK(consistent);
  CHECK(counts[0] == 0 && counts[1] == 0 && counts[2] == 0);
  for (int i = 3; i < 8; ++i) CHECK_MSG(counts[i] > 150 && counts[i] < 250, "count " << i << " = " << counts[i]);
  // Same seed, same batch.
  minnorm::Rng r1(9), r2(9);
  minnorm::TransitionBatch<float> b1, b2;
  buf.sample(16, r1, b1);
  buf.sample(16, r2, b2);
  CHECK(b1.reward == b2.reward && b1.obs == b2.obs);
  // No allocation once the batch is sized.
  Eigen::internal::set_is_malloc_allowed(false);
  buf.sample(16, r1, b1);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK_THROWS(buf.add(VectorXd(3), VectorXd(1), 0.0, VectorXd(2), false));
  CHECK_THROWS(minnorm::ReplayBuffer<float>(2, 1, 0));
  return minnorm_test::report();
}
