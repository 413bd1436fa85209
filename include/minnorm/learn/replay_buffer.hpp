// Experience replay (Lin 1992; as used by SAC): a ring of transitions (s, a, r, s', terminated),
// preallocated once, stored column-wise so a sampled minibatch is directly a features x batch matrix.
// Uniform sampling with replacement from an Rng; "terminated" only (never "truncated"): time limits bootstrap.
#pragma once

#include <Eigen/Core>
#include <algorithm>

#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"

namespace minnorm {

template <class Scalar>
struct TransitionBatch {
  using MatS = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using RowS = Eigen::Matrix<Scalar, 1, Eigen::Dynamic>;
  MatS obs, action, next_obs;  // features x B
  RowS reward, terminated;     // 1 x B; terminated is 0 or 1
  void resize(int obs_dim, int act_dim, Eigen::Index B) {
    if (obs.cols() == B && obs.rows() == obs_dim && action.rows() == act_dim) return;
    obs.resize(obs_dim, B), next_obs.resize(obs_dim, B), action.resize(act_dim, B);
    reward.resize(1, B), terminated.resize(1, B);
  }
};

template <class Scalar>
class ReplayBuffer {
 public:
  using MatS = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using RowS = Eigen::Matrix<Scalar, 1, Eigen::Dynamic>;

  ReplayBuffer() = default;
  ReplayBuffer(int obs_dim, int act_dim, Eigen::Index capacity)
      : obs_dim_(obs_dim), act_dim_(act_dim), capacity_(capacity) {
    MINNORM_REQUIRE(obs_dim >= 1 && act_dim >= 1 && capacity >= 1, "ReplayBuffer: obs_dim ", obs_dim, ", act_dim ",
                    act_dim, ", capacity ", capacity, ", expected all >= 1");
    obs_.resize(obs_dim, capacity), next_obs_.resize(obs_dim, capacity), action_.resize(act_dim, capacity);
    reward_.resize(1, capacity), terminated_.resize(1, capacity);
  }

  template <class DO, class DA, class DN>
  void add(const Eigen::MatrixBase<DO>& obs, const Eigen::MatrixBase<DA>& action, double reward,
           const Eigen::MatrixBase<DN>& next_obs, bool terminated) {
    MINNORM_REQUIRE(obs.size() == obs_dim_ && next_obs.size() == obs_dim_ && action.size() == act_dim_,
                    "ReplayBuffer::add: sizes obs ", obs.size(), ", action ", action.size(), ", next ", next_obs.size(),
                    ", expected ", obs_dim_, ", ", act_dim_, ", ", obs_dim_);
    obs_.col(head_) = obs.template cast<Scalar>();
    action_.col(head_) = action.template cast<Scalar>();
    next_obs_.col(head_) = next_obs.template cast<Scalar>();
    reward_(head_) = static_cast<Scalar>(reward);
    terminated_(head_) = terminated ? Scalar(1) : Scalar(0);
    head_ = (head_ + 1) % capacity_;
    size_ = std::min(size_ + 1, capacity_);
  }

  // B indices uniform in [0, size) (with replacement) into out; no allocation once out is sized.
  void sample(Eigen::Index B, Rng& rng, TransitionBatch<Scalar>& out) const {
    MINNORM_REQUIRE(size_ > 0, "ReplayBuffer::sample: the buffer is empty");
    out.resize(obs_dim_, act_dim_, B);
    for (Eigen::Index j = 0; j < B; ++j) {
      // 53 random bits scaled to [0, size): portable (no std distribution), bias below size / 2^53.
      const auto i = std::min(size_ - 1, static_cast<Eigen::Index>(uniform01(rng) * static_cast<double>(size_)));
      out.obs.col(j) = obs_.col(i);
      out.action.col(j) = action_.col(i);
      out.next_obs.col(j) = next_obs_.col(i);
      out.reward(j) = reward_(i);
      out.terminated(j) = terminated_(i);
    }
  }

  Eigen::Index size() const { return size_; }
  Eigen::Index capacity() const { return capacity_; }
  Eigen::Index head() const { return head_; }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }

  // Raw storage for checkpoints (columns [0, size) are valid).
  MatS& obs_storage() { return obs_; }
  MatS& action_storage() { return action_; }
  MatS& next_obs_storage() { return next_obs_; }
  RowS& reward_storage() { return reward_; }
  RowS& terminated_storage() { return terminated_; }
  const MatS& obs_storage() const { return obs_; }
  const MatS& action_storage() const { return action_; }
  const MatS& next_obs_storage() const { return next_obs_; }
  const RowS& reward_storage() const { return reward_; }
  const RowS& terminated_storage() const { return terminated_; }
  void set_cursor(Eigen::Index size, Eigen::Index head) {
    MINNORM_REQUIRE(
        size >= 0 && size <= capacity_ && head >= 0 && head < capacity_ && (size == capacity_ || head == size),
        "ReplayBuffer::set_cursor: size ", size, ", head ", head, " invalid for capacity ", capacity_);
    size_ = size, head_ = head;
  }

 private:
  int obs_dim_ = 0, act_dim_ = 0;
  Eigen::Index capacity_ = 0, size_ = 0, head_ = 0;
  MatS obs_, action_, next_obs_;
  RowS reward_, terminated_;
};

}  // namespace minnorm
