// The one map from a learner's normalized action a in [-1, 1]^m to the input of a residual controller:
// u = clip(u_m + S . clip(a, -1, 1), -box, box). S bounds the learned part per input; box is the actuator's
// bound on the sum (infinite: none). Environments, learned controllers and deployment all use this map.
#pragma once

#include <Eigen/Core>
#include <limits>

#include "minnorm/core/require.hpp"

namespace minnorm {

struct ResidualBound {
  Eigen::VectorXd scale;                                 // S per input, each > 0
  double box = std::numeric_limits<double>::infinity();  // |u_j| <= box after the sum

  ResidualBound(Eigen::VectorXd s, double input_box = std::numeric_limits<double>::infinity())
      : scale(std::move(s)), box(input_box) {
    MINNORM_REQUIRE(scale.size() >= 1 && (scale.array() > 0).all() && scale.allFinite(),
                    "ResidualBound: every scale must be finite and > 0 (got ", scale.transpose(), ")");
    MINNORM_REQUIRE(box > 0, "ResidualBound: box is ", box, ", expected > 0");
  }
  // The same S for each of m inputs.
  ResidualBound(int m, double s, double input_box = std::numeric_limits<double>::infinity())
      : ResidualBound(Eigen::VectorXd::Constant(m, s), input_box) {}

  int size() const { return static_cast<int>(scale.size()); }

  template <class DU, class DA>
  Eigen::Matrix<double, DU::RowsAtCompileTime, 1> compose(const Eigen::MatrixBase<DU>& u_m,
                                                          const Eigen::MatrixBase<DA>& a) const {
    MINNORM_REQUIRE(u_m.size() == scale.size() && a.size() == scale.size(), "ResidualBound: u_m has ", u_m.size(),
                    " entries and a ", a.size(), ", expected ", scale.size());
    const Eigen::Matrix<double, DU::RowsAtCompileTime, 1> u =
        u_m.template cast<double>() + scale.cwiseProduct(a.template cast<double>().cwiseMax(-1.0).cwiseMin(1.0));
    return u.cwiseMax(-box).cwiseMin(box);
  }
};

}  // namespace minnorm
