// Seeded randomness: same seed, same numbers; normal draws have the right moments.
#include "minnorm/core/random.hpp"
#include "check.hpp"

int main() {
  minnorm::Rng a(7), b(7), c(8);
  const double xa = minnorm::standard_normal(a), xb = minnorm::standard_normal(b), xc = minnorm::standard_normal(c);
  CHECK(xa == xb);
  CHECK(xa != xc);
  minnorm::Rng r(1);
  const int n = 200000;
  double m = 0, m2 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = minnorm::standard_normal(r);
    m += z, m2 += z * z;
  }
  m /= n, m2 /= n;
  CHECK_NEAR(m, 0.0, 0.01);
  CHECK_NEAR(m2, 1.0, 0.015);
  double u_min = 1, u_max = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = minnorm::uniform01(r);
    u_min = std::min(u_min, u), u_max = std::max(u_max, u);
  }
  CHECK(u_min >= 0.0 && u_min < 0.01 && u_max < 1.0 && u_max > 0.99);
  CHECK(minnorm::derive_seed(1, 0) != minnorm::derive_seed(1, 1));
  return minnorm_test::report();
}
