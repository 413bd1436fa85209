// A user's program: include the umbrella header, use a few core pieces, exit 0 when they work.
#include <minnorm/minnorm.hpp>

#include <cstdio>

int main() {
  minnorm::Vector<2> x(1.0, 0.0);
  const auto xdot = [](const minnorm::Vector<2>& s) { return minnorm::Vector<2>(s(1), -s(0)); };
  const minnorm::Vector<2> y = minnorm::rk4_integrate(xdot, x, 1.0, 100);
  const bool ok = std::abs(y(0) - std::cos(1.0)) < 1e-8;
  std::printf("consumer: rk4 %s\n", ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
