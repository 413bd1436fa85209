// Quadratic CLF: gradient against finite differences; bad P rejected.
#include "minnorm/clf/quadratic_clf.hpp"
#include "check.hpp"
#include "minnorm/core/random.hpp"

using namespace minnorm;

int main() {
  Matrix<4, 4> P = Matrix<4, 4>::Zero();
  P.topLeftCorner<2, 2>().diagonal().setConstant(1.5);
  P.topRightCorner<2, 2>().diagonal().setConstant(0.5);
  P.bottomLeftCorner<2, 2>().diagonal().setConstant(0.5);
  P.bottomRightCorner<2, 2>().diagonal().setConstant(0.5);
  const QuadraticClf<4> V(P, Matrix<4, 4>::Identity(), 2.0);
  Rng rng(1);
  const double h = std::cbrt(1e-16);
  for (int t = 0; t < 20; ++t) {
    const Vector<4> x = normal_vector<4>(rng);
    Matrix<1, 4> fd;
    for (int i = 0; i < 4; ++i) {
      Vector<4> e = Vector<4>::Zero();
      e(i) = h;
      fd(i) = (V.value(x + e) - V.value(x - e)) / (2 * h);
    }
    CHECK_MATRIX_NEAR(V.gradient(x), fd, 1e-7);
    CHECK_NEAR(V.sigma(x), x.squaredNorm(), 1e-12);
  }
  CHECK_THROWS(QuadraticClf<4>(-P, Matrix<4, 4>::Identity(), 2.0));
  CHECK_THROWS(
      QuadraticClf<4>(Matrix<4, 4>(Vector<4>(1, 1, 1, 0).asDiagonal()), Matrix<4, 4>::Identity(), 2.0));  // singular
  CHECK_THROWS(QuadraticClf<4>(P, Matrix<4, 4>::Identity(), 0.0));
  return minnorm_test::report();
}
