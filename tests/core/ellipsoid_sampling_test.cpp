// Samples lie in W^c and fill it uniformly: the share inside the half-size ellipsoid is 1/2^N, each
// coordinate's mean is 0, and whitening maps the boundary to the unit sphere.
#include "minnorm/core/ellipsoid_sampling.hpp"
#include "check.hpp"

using namespace minnorm;

int main() {
  Matrix<4, 4> P;
  P << 1.5, 0, 0.5, 0, 0, 1.5, 0, 0.5, 0.5, 0, 0.5, 0, 0, 0.5, 0, 0.5;
  const double c = 2.0;
  const EllipsoidSampler<4> s(P, c);
  Rng rng(9);
  const int n = 100000;
  int inside = 0, inner = 0;
  Vector<4> mean = Vector<4>::Zero();
  for (int i = 0; i < n; ++i) {
    const Vector<4> x = s.sample(rng);
    const double v = x.dot(P * x);
    inside += v <= c * (1 + 1e-12);
    inner += v <= c / 4;  // the ellipsoid scaled by 1/2 holds 1/16 of the volume
    mean += x;
  }
  CHECK(inside == n);
  CHECK_NEAR(static_cast<double>(inner) / n, 1.0 / 16, 0.004);
  CHECK_MATRIX_NEAR(mean / n, Vector<4>::Zero(), 0.01);
  const Vector<4> x = s.sample(rng);
  CHECK_NEAR(s.whiten(x).squaredNorm(), x.dot(P * x) / c, 1e-12);
  CHECK_THROWS(EllipsoidSampler<4>(-P, c));
  CHECK_THROWS(EllipsoidSampler<4>(P, 0.0));
  return minnorm_test::report();
}
