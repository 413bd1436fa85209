// Precondition and finiteness checks that can never be compiled out.
// MINNORM_REQUIRE throws std::invalid_argument with the offending values in the message;
// MINNORM_CHECK_FINITE throws minnorm::NonFiniteError naming where a number first went bad.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace minnorm {

// Thrown when a computed number becomes NaN or infinite; the message names where.
struct NonFiniteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace detail {
template <class... Args>
std::string concat(Args&&... args) {
  std::ostringstream os;
  (os << ... << std::forward<Args>(args));
  return os.str();
}
}  // namespace detail

}  // namespace minnorm

#define MINNORM_REQUIRE(cond, ...)                                                    \
  do {                                                                                \
    if (!(cond)) throw std::invalid_argument(::minnorm::detail::concat(__VA_ARGS__)); \
  } while (false)

// value: anything with .allFinite() (Eigen) or a scalar.
#define MINNORM_CHECK_FINITE(value, ...)                                                               \
  do {                                                                                                 \
    if (!::minnorm::detail::all_finite(value))                                                         \
      throw ::minnorm::NonFiniteError(::minnorm::detail::concat("non-finite value in ", __VA_ARGS__)); \
  } while (false)

#include <cmath>
#include <type_traits>
namespace minnorm::detail {
template <class T>
bool all_finite(const T& v) {
  if constexpr (std::is_arithmetic_v<T>)
    return std::isfinite(v);
  else
    return v.allFinite();
}
}  // namespace minnorm::detail
