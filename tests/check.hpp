// A tiny assertion header for our tests (no framework): each CHECK that fails prints where and
// why and counts; return minnorm_test::report() from main so the failure count is the exit code.
#pragma once

#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>

namespace minnorm_test {
inline int& failures() {
  static int n = 0;
  return n;
}
inline int& checks() {
  static int n = 0;
  return n;
}
inline void fail(const char* file, int line, const std::string& what) {
  ++failures();
  std::cerr << file << ":" << line << ": FAILED: " << what << "\n";
}
inline int report() {
  std::cout << checks() - failures() << " passed, " << failures() << " failed\n";
  if (checks() == 0) {
    std::cerr << "no checks ran\n";
    return 1;
  }
  return failures() == 0 ? 0 : 1;
}
}  // namespace minnorm_test

#define CHECK(cond)                                             \
  do {                                                          \
    ++minnorm_test::checks();                                   \
    if (!(cond)) minnorm_test::fail(__FILE__, __LINE__, #cond); \
  } while (false)

#define CHECK_MSG(cond, ...)                             \
  do {                                                   \
    ++minnorm_test::checks();                            \
    if (!(cond)) {                                       \
      std::ostringstream os_;                            \
      os_ << #cond << ": " << __VA_ARGS__;               \
      minnorm_test::fail(__FILE__, __LINE__, os_.str()); \
    }                                                    \
  } while (false)

#define CHECK_NEAR(a, b, tol)                                                                                    \
  do {                                                                                                           \
    ++minnorm_test::checks();                                                                                    \
    const double a_ = (a), b_ = (b), t_ = (tol);                                                                 \
    if (!(std::abs(a_ - b_) <= t_)) {                                                                            \
      std::ostringstream os_;                                                                                    \
      os_.precision(12);                                                                                         \
      os_ << #a << " = " << a_ << " vs " << #b << " = " << b_ << " (|diff| " << std::abs(a_ - b_) << " > " << t_ \
          << ")";                                                                                                \
      minnorm_test::fail(__FILE__, __LINE__, os_.str());                                                         \
    }                                                                                                            \
  } while (false)

// Max-abs difference of two Eigen expressions of equal shape.
#define CHECK_MATRIX_NEAR(A, B, tol)                                                                                 \
  do {                                                                                                               \
    ++minnorm_test::checks();                                                                                        \
    const auto A_ = ((A)).eval();                                                                                    \
    const auto B_ = ((B)).eval();                                                                                    \
    if (A_.rows() != B_.rows() || A_.cols() != B_.cols()) {                                                          \
      std::ostringstream os_;                                                                                        \
      os_ << #A << " is " << A_.rows() << "x" << A_.cols() << ", " << #B << " is " << B_.rows() << "x" << B_.cols(); \
      minnorm_test::fail(__FILE__, __LINE__, os_.str());                                                             \
    } else {                                                                                                         \
      const double d_ = (A_ - B_).cwiseAbs().maxCoeff();                                                             \
      if (!(d_ <= (tol))) {                                                                                          \
        std::ostringstream os_;                                                                                      \
        os_.precision(10);                                                                                           \
        os_ << #A << " vs " << #B << ": max |diff| " << d_ << " > " << (tol) << "\n"                                 \
            << #A << " =\n"                                                                                          \
            << A_ << "\n"                                                                                            \
            << #B << " =\n"                                                                                          \
            << B_;                                                                                                   \
        minnorm_test::fail(__FILE__, __LINE__, os_.str());                                                           \
      }                                                                                                              \
    }                                                                                                                \
  } while (false)

#define CHECK_THROWS(expr)                                                            \
  do {                                                                                \
    ++minnorm_test::checks();                                                         \
    bool thrown_ = false;                                                             \
    try {                                                                             \
      (void)(expr);                                                                   \
    } catch (const std::exception&) {                                                 \
      thrown_ = true;                                                                 \
    }                                                                                 \
    if (!thrown_) minnorm_test::fail(__FILE__, __LINE__, "expected a throw: " #expr); \
  } while (false)
