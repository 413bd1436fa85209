// Policy files of train_rabbit (minnorm_bullet/rabbit_policy_file.hpp).
#include "minnorm_bullet/rabbit_policy_file.hpp"

#include <cmath>

#include "minnorm/core/require.hpp"
#include "minnorm/learn/sac_checkpoint.hpp"
#include "minnorm_bullet/rabbit_training.hpp"

namespace minnorm::bullet {

namespace {
const std::string kBoundRecord = "rabbit.residual_limit";
}

void write_rabbit_policy(io::CheckpointWriter& w, const Sac<float>& sac, double residual_limit) {
  MINNORM_REQUIRE(std::isfinite(residual_limit) && residual_limit > 0, "write_rabbit_policy: residual_limit ",
                  residual_limit);
  w.matrix(kBoundRecord, Eigen::Matrix<double, 1, 1>::Constant(residual_limit));
  sac.save(w, false);
}

RabbitPolicy load_rabbit_policy(const std::string& path, double residual_limit) {
  return load_rabbit_policy(path, residual_limit, rabbit_sac_config(0));
}

RabbitPolicy load_rabbit_policy(const std::string& path, double residual_limit, const SacConfig& shape) {
  MINNORM_REQUIRE(std::isfinite(residual_limit) && residual_limit >= 0, "load_rabbit_policy: residual_limit ",
                  residual_limit);
  io::CheckpointReader r(path);
  RabbitPolicy p;
  if (r.next_is(kBoundRecord)) {
    Eigen::Matrix<double, 1, 1> s;
    r.matrix(kBoundRecord, s);
    if (!(s(0) > 0)) r.fail("record '", kBoundRecord, "' is ", s(0), ", expected a bound > 0");
    if (residual_limit > 0 && s(0) != residual_limit)
      r.fail("the policy was trained with residual bound ", s(0), " N m, not the ", residual_limit,
             " N m asked for (leave the bound out to use the file's)");
    p.residual_limit = s(0);
  } else {
    if (residual_limit == 0)
      r.fail(
          "records no residual bound (a policy file of an older train_rabbit): give the bound it was trained "
          "with");
    p.residual_limit = residual_limit;
  }
  p.actor = load_sac_actor<float>(r, shape);
  return p;
}

}  // namespace minnorm::bullet
