# minnorm::bullet: the compiled Bullet (btMultiBody) plant for RABBIT, and what runs on it (walks, walk
# studies, the learning environment, SAC training); their reports are in minnorm::experiments. Its public
# headers (include/minnorm_bullet/) contain no Bullet types, so consumers need Bullet only at link time.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(BulletFloat64)
if(NOT BulletFloat64_FOUND)
  message(FATAL_ERROR
    "minnorm: Bullet (double precision) not found: need btBulletDynamicsCommon.h and the libraries "
    "BulletDynamics-float64, BulletCollision-float64, LinearMath-float64. Install libbullet-dev "
    "(Debian/Ubuntu: apt-get install libbullet-dev), or configure with -DMINNORM_WITH_BULLET=OFF "
    "to build without the Bullet plant.")
endif()

add_library(minnorm_bullet STATIC rabbit_plant.cpp walk.cpp perturbed_start.cpp rabbit_env.cpp rabbit_training.cpp
  walk_study.cpp phase_rate_reference.cpp rabbit_policy_file.cpp)
add_library(minnorm::bullet ALIAS minnorm_bullet)
target_include_directories(minnorm_bullet PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(minnorm_bullet
  PUBLIC minnorm::rabbit
  PRIVATE $<BUILD_INTERFACE:minnorm_project_flags> BulletFloat64::BulletFloat64)
# As for minnorm_compiled_library: fixed-size Eigen types in our headers change layout with the ISA.
minnorm_native_library(minnorm_bullet)
set_target_properties(minnorm_bullet PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME bullet)
