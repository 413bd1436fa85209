// A learned double-pendulum controller (PendulumControllerFile, experiments/pendulum_experiment.hpp) as a file, in
// the checkpoint container of io/checkpoint.hpp (magic, version, named records, checksum) with its own format name
// and version.
#pragma once

#include <string>

#include "minnorm/core/types.hpp"
#include "minnorm_experiments/pendulum_experiment.hpp"

namespace minnorm::experiments {

// Writes atomically (temporary file, then rename); throws io::CheckpointError on failure.
void save_pendulum_controller(const std::string& path, const PendulumControllerFile& f);
// Reads and checks a file: a missing, truncated, corrupt, foreign or inconsistent file (wrong shapes, non-finite or
// absurd numbers) is refused with an io::CheckpointError naming the file and what is wrong.
PendulumControllerFile load_pendulum_controller(const std::string& path);

}  // namespace minnorm::experiments
