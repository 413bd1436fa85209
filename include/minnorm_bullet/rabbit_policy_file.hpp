// A train_rabbit policy file (policy.ckpt, or a --snapshots file): the residual bound S the policy was trained
// with, then the SAC learner's records without the replay buffer. The bound is part of the controller
// (u = clip(u_model + S a)), so a walk reads it from the file instead of trusting a flag to match.
#pragma once

#include <string>

#include "minnorm/io/checkpoint.hpp"
#include "minnorm/learn/sac.hpp"

namespace minnorm::bullet {

struct RabbitPolicy {
  SquashedGaussianPolicy<float> actor;
  double residual_limit = 0;  // S, N m per joint
};

// The records of a policy file into w: the bound, then `sac` (no replay).
void write_rabbit_policy(io::CheckpointWriter& w, const Sac<float>& sac, double residual_limit);

// Reads a policy file (its actor only; no trainer is built). residual_limit > 0 asks for that bound: a file that
// records another one is refused, and a file without one (written before the bound was recorded: a plain SAC
// checkpoint) takes it. residual_limit = 0 takes the file's, and refuses a file without one. Errors are
// io::CheckpointError naming the file. The actor has the shape of `shape` (train_rabbit's: rabbit_sac_config).
RabbitPolicy load_rabbit_policy(const std::string& path, double residual_limit = 0);
RabbitPolicy load_rabbit_policy(const std::string& path, double residual_limit, const SacConfig& shape);

}  // namespace minnorm::bullet
