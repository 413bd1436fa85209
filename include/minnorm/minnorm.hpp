// minnorm: learn min-norm stabilizing controllers for systems with unknown dynamics.
// Umbrella header for the core (Eigen only, no Bullet). Westenbroek et al., CDC 2020.
#pragma once

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/core/rk4.hpp"
#include "minnorm/core/types.hpp"
