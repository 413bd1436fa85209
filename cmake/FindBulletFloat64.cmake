# Finds double-precision Bullet (Debian's libbullet-dev: the *-float64 libraries) and defines the imported target
# BulletFloat64::BulletFloat64 (headers, BT_USE_DOUBLE_PRECISION, the three libraries minnorm::bullet uses).
# Used by our own build and, installed next to minnormConfig.cmake, by find_package(minnorm COMPONENTS bullet):
# Debian's BulletConfig-float64.cmake is not found by find_package under that name, and CMake's FindBullet
# looks for the single-precision libraries, whose btScalar does not match ours.
find_path(BulletFloat64_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet)
find_library(BulletFloat64_DYNAMICS BulletDynamics-float64)
find_library(BulletFloat64_COLLISION BulletCollision-float64)
find_library(BulletFloat64_LINEARMATH LinearMath-float64)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(BulletFloat64
  REQUIRED_VARS BulletFloat64_INCLUDE_DIR BulletFloat64_DYNAMICS BulletFloat64_COLLISION BulletFloat64_LINEARMATH
  REASON_FAILURE_MESSAGE "need btBulletDynamicsCommon.h and BulletDynamics-float64, BulletCollision-float64, LinearMath-float64 (Debian/Ubuntu: apt-get install libbullet-dev)")
if(BulletFloat64_FOUND AND NOT TARGET BulletFloat64::BulletFloat64)
  add_library(BulletFloat64::BulletFloat64 INTERFACE IMPORTED)
  # SYSTEM: Bullet's own headers warn under -Wall -Wextra -Wpedantic; those warnings are not ours.
  set_target_properties(BulletFloat64::BulletFloat64 PROPERTIES
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${BulletFloat64_INCLUDE_DIR}"
    INTERFACE_INCLUDE_DIRECTORIES "${BulletFloat64_INCLUDE_DIR}"
    # Bullet's headers change layout with the precision: this must match the *-float64 libraries.
    INTERFACE_COMPILE_DEFINITIONS BT_USE_DOUBLE_PRECISION
    # Dynamics before Collision before LinearMath: the order a static link needs.
    INTERFACE_LINK_LIBRARIES "${BulletFloat64_DYNAMICS};${BulletFloat64_COLLISION};${BulletFloat64_LINEARMATH}")
endif()
