# minnorm::bullet: the compiled Bullet (btMultiBody) plant for RABBIT, and what runs on it (walks and
# their reports, the learning environment, SAC training). Its public headers (include/minnorm_bullet/)
# contain no Bullet types, so consumers need Bullet only at link time.
# Debian's libbullet-dev ships double-precision *-float64 libraries; its BulletConfig-float64.cmake
# is not found by find_package under that name, so we locate headers and libraries ourselves.
find_path(MINNORM_BULLET_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet)
find_library(MINNORM_BULLET_DYNAMICS BulletDynamics-float64)
find_library(MINNORM_BULLET_COLLISION BulletCollision-float64)
find_library(MINNORM_BULLET_LINEARMATH LinearMath-float64)
if(NOT MINNORM_BULLET_INCLUDE_DIR OR NOT MINNORM_BULLET_DYNAMICS OR NOT MINNORM_BULLET_COLLISION
   OR NOT MINNORM_BULLET_LINEARMATH)
  message(FATAL_ERROR
    "minnorm: Bullet (double precision) not found: need btBulletDynamicsCommon.h and the libraries "
    "BulletDynamics-float64, BulletCollision-float64, LinearMath-float64. Install libbullet-dev "
    "(Debian/Ubuntu: apt-get install libbullet-dev), or configure with -DMINNORM_WITH_BULLET=OFF "
    "to build without the Bullet plant.")
endif()

add_library(minnorm_bullet rabbit_plant.cpp walk.cpp walk_report.cpp perturbed_start.cpp rabbit_env.cpp
  rabbit_training.cpp walk_study.cpp rabbit_report.cpp)
add_library(minnorm::bullet ALIAS minnorm_bullet)
target_include_directories(minnorm_bullet PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
# SYSTEM: Bullet's own headers warn under -Wall -Wextra -Wpedantic; those warnings are not ours.
target_include_directories(minnorm_bullet SYSTEM PRIVATE ${MINNORM_BULLET_INCLUDE_DIR})
# Bullet's headers change layout with the precision: this must match the *-float64 libraries.
target_compile_definitions(minnorm_bullet PRIVATE BT_USE_DOUBLE_PRECISION)
target_link_libraries(minnorm_bullet
  PUBLIC minnorm::rabbit
  PRIVATE $<BUILD_INTERFACE:minnorm_project_flags> ${MINNORM_BULLET_DYNAMICS} ${MINNORM_BULLET_COLLISION} ${MINNORM_BULLET_LINEARMATH})
# As for minnorm_compiled_library: fixed-size Eigen types in our headers change layout with the ISA.
if(MINNORM_NATIVE)
  target_compile_options(minnorm_bullet PUBLIC -march=native)
endif()
set_target_properties(minnorm_bullet PROPERTIES POSITION_INDEPENDENT_CODE ON)
