# minnorm: learning min-norm stabilizing controllers for systems with unknown dynamics.
# Core: header-only INTERFACE target minnorm::minnorm (Eigen only).
# Compiled (Eigen only): minnorm::rabbit (src/rabbit). Optional: minnorm::bullet, the compiled Bullet plant for
# RABBIT (src/bullet). These three install and export (find_package(minnorm CONFIG COMPONENTS bullet)), with the
# apps and models/ (docs/architecture.md, "Installing"). minnorm::experiments (src/experiments, headers in
# include/minnorm_experiments): the apps' experiment drivers and report writers, linked into the apps, not installed.
cmake_minimum_required(VERSION 3.20)
project(minnorm VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(MINNORM_TOP_LEVEL ON)
else()
  set(MINNORM_TOP_LEVEL OFF)
endif()

option(MINNORM_NATIVE "Compile our own apps and tests that link no compiled part with -march=native" ON)
# Fixed-size Eigen types change size and alignment with the ISA (16-byte SSE vs 32/64-byte AVX), so code that
# links a compiled part must be compiled with the same -march as that part, or the two disagree on struct layouts.
# Hence -march=native on the compiled parts is opt-in and, when on, PUBLIC: every target linking them, ours and an
# installed package's consumers alike, then gets it too.
option(MINNORM_EXPORT_NATIVE "Compile minnorm::rabbit, ::experiments and ::bullet with -march=native and propagate it to everything linking them (installed consumers included)" OFF)
option(MINNORM_BUILD_TESTS "Build the tests" ${MINNORM_TOP_LEVEL})
option(MINNORM_BUILD_APPS "Build the apps" ${MINNORM_TOP_LEVEL})
option(MINNORM_BUILD_LIBS "Build the compiled parts minnorm::rabbit, minnorm::experiments (and minnorm::bullet)" ON)
option(MINNORM_WITH_BULLET "Build the Bullet plant (needs libbullet-dev, double precision; needs MINNORM_BUILD_LIBS)" ON)
option(MINNORM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(MINNORM_FUZZ "Build libFuzzer targets (clang only)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)  # core/parallel.hpp (std::thread)
include(GNUInstallDirs)

add_library(minnorm INTERFACE)
add_library(minnorm::minnorm ALIAS minnorm)
target_include_directories(minnorm INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(minnorm INTERFACE Eigen3::Eigen Threads::Threads)
target_compile_features(minnorm INTERFACE cxx_std_20)
target_compile_definitions(minnorm INTERFACE
  $<BUILD_INTERFACE:MINNORM_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models">
  $<INSTALL_INTERFACE:MINNORM_MODELS_DIR="$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/minnorm/models">)

# Flags for our own targets only (never pushed onto consumers).
add_library(minnorm_project_flags INTERFACE)
target_compile_options(minnorm_project_flags INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12's AVX-512 intrinsics headers warn about their own _mm512_undefined_* values once inlined
# into Eigen code (GCC bug 105593, fixed in GCC 13), and -Warray-bounds misfires on Eigen's
# AVX-512 loads of small dynamic matrices: silence only these false positives, only where -march=native is on.
add_library(minnorm_native_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(minnorm_native_warnings INTERFACE -Wno-maybe-uninitialized -Wno-uninitialized -Wno-array-bounds)
endif()
if(MINNORM_SANITIZE)
  target_compile_options(minnorm_project_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(minnorm_project_flags INTERFACE -fsanitize=address,undefined)
endif()

# Compiled parts: the non-template code (RABBIT's model and controllers, the experiment drivers) is
# compiled once into static libraries instead of in every app and test that includes it.
# -march=native only with MINNORM_EXPORT_NATIVE, and then PUBLIC (see the option).
function(minnorm_native_library target)
  if(MINNORM_EXPORT_NATIVE)
    target_compile_options(${target} PUBLIC -march=native)
    target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:minnorm_native_warnings>)
  endif()
endfunction()
function(minnorm_compiled_library name)
  add_library(minnorm_${name} STATIC ${ARGN})
  add_library(minnorm::${name} ALIAS minnorm_${name})
  target_link_libraries(minnorm_${name} PUBLIC minnorm::minnorm PRIVATE $<BUILD_INTERFACE:minnorm_project_flags>)
  minnorm_native_library(minnorm_${name})
  set_target_properties(minnorm_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
endfunction()
if(MINNORM_BUILD_LIBS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/rabbit/CMakeLists.txt)
  add_subdirectory(src/rabbit)
endif()
if(MINNORM_WITH_BULLET AND MINNORM_BUILD_LIBS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/bullet/CMakeLists.txt)
  add_subdirectory(src/bullet)
endif()
# The apps' experiment drivers and report writers (not installed): after the Bullet part, whose reports it holds.
if(MINNORM_BUILD_LIBS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/experiments/CMakeLists.txt)
  add_subdirectory(src/experiments)
endif()

# Helper: link an app or test against the compiled parts whose headers its source includes
# (minnorm/rabbit/ -> minnorm::rabbit, minnorm_bullet/ -> minnorm::bullet, minnorm_experiments/ ->
# minnorm::experiments, and its RABBIT reports -> minnorm::experiments_rabbit, which needs Bullet: the pendulum apps
# do not); when such a part is not built, the target is left out of the build and its test skipped.
set(MINNORM_RABBIT_REPORTS_REGEX "minnorm_experiments/(rabbit_report|rabbit_restarts|walk_report|robustness|robustness_report)\\.hpp")
# It gets -march=native with MINNORM_NATIVE only when it links no compiled part (which decide for themselves).
function(minnorm_link_for_source target source)
  target_link_libraries(${target} PRIVATE minnorm::minnorm minnorm_project_flags)
  file(STRINGS ${source} includes REGEX "#include [<\"]minnorm(/rabbit|_experiments|_bullet)/")
  if(includes)
    if(MINNORM_EXPORT_NATIVE)
      target_link_libraries(${target} PRIVATE minnorm_native_warnings)
    endif()
  elseif(MINNORM_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
    target_link_libraries(${target} PRIVATE minnorm_native_warnings)
  endif()
  foreach(part rabbit experiments bullet experiments_rabbit)
    if(part STREQUAL "rabbit")
      set(pattern "minnorm/rabbit/")
    elseif(part STREQUAL "experiments_rabbit")
      set(pattern "${MINNORM_RABBIT_REPORTS_REGEX}")
    else()
      set(pattern "minnorm_${part}/")
    endif()
    if(NOT includes MATCHES "${pattern}")
      continue()
    endif()
    if(TARGET minnorm_${part})
      target_link_libraries(${target} PRIVATE minnorm::${part})
    else()
      set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL ON)
      set(${target}_SKIPPED ON PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

if(MINNORM_BUILD_APPS)
  file(GLOB minnorm_apps CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
  foreach(src ${minnorm_apps})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    minnorm_link_for_source(${name} ${src})
  endforeach()
endif()

if(MINNORM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Packaging: find_package(minnorm CONFIG [COMPONENTS rabbit bullet]) gives minnorm::minnorm and the compiled
# parts that were built; the apps go to bin/, the models to share/minnorm/models (where the installed apps look
# for them: rabbit/models_dir.hpp). minnorm::experiments (the apps' drivers and report writers) is linked into the
# apps and not installed.
include(CMakePackageConfigHelpers)
install(DIRECTORY include/minnorm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/minnorm/models)
set(minnorm_installed minnorm)
if(TARGET minnorm_rabbit)
  list(APPEND minnorm_installed minnorm_rabbit)
endif()
install(TARGETS ${minnorm_installed} EXPORT minnormTargets)
install(EXPORT minnormTargets NAMESPACE minnorm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/minnorm)
# The Bullet part has its own export file, read only when the bullet component is asked for: a consumer of the
# core alone then needs no Bullet.
if(TARGET minnorm_bullet)
  install(DIRECTORY include/minnorm_bullet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS minnorm_bullet EXPORT minnormBulletTargets)
  install(EXPORT minnormBulletTargets NAMESPACE minnorm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/minnorm)
  install(FILES cmake/FindBulletFloat64.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/minnorm)
endif()
if(MINNORM_BUILD_APPS)
  foreach(src ${minnorm_apps})
    get_filename_component(name ${src} NAME_WE)
    if(NOT ${name}_SKIPPED)
      install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    endif()
  endforeach()
endif()
configure_package_config_file(cmake/minnormConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/minnormConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/minnorm)
# Arch-independent only while nothing compiled is installed (a 32-bit consumer cannot link 64-bit libraries).
set(minnorm_arch_independent ARCH_INDEPENDENT)
if(TARGET minnorm_rabbit OR TARGET minnorm_bullet)
  set(minnorm_arch_independent "")
endif()
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/minnormConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ${minnorm_arch_independent})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/minnormConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/minnormConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/minnorm)
