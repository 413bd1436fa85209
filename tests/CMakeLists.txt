# How a test is added:
# - a unit test: a file tests/<dir>/<name>_test.cpp whose `int main()` returns minnorm_test::report() (check.hpp).
#   The glob below picks it up (no list to edit); ctest names it <dir>/<name>_test. A file whose first lines
#   contain "// label: slow" is labelled slow (ctest -LE slow skips it; the sanitized build does not compile it).
# - an app's end-to-end test: a script in tests/apps/ registered below with minnorm_app_test or add_test.
#
# The unit tests of a folder are linked into one program, tests_<dir>, rather than one program per file: linking
# ~70 programs of Eigen-heavy objects was a large part of .ci/run's build. Each file keeps its own object and its
# own main, renamed minnorm_test_main_<name> (-Dmain=...); a generated dispatcher runs `tests_<dir> <name>_test`, so
# ctest still runs one test per file, in a process of its own, and reports a failure per file. A folder gets more
# than one program when its files link different compiled parts (minnorm_link_for_source decides per program, and
# a part that is not built must skip only the files that need it) or configure the headers with #define / #undef
# lines before their first #include (EIGEN_RUNTIME_NO_MALLOC, NDEBUG: the inline Eigen code of such a file differs
# from the others', and the linker would keep one copy for all). Helpers of a test file must have internal linkage
# (static or an anonymous namespace): a template or inline function of the same name in two files of one program
# would be merged silently, so the build refuses it (one_definition.cmake, run after each program is linked).
# Off in the sanitized build, so that one build still compiles each test file as written: the precompiled header
# comes before a file's first #include, and would hide a tested header that forgot one of its own includes.
option(MINNORM_TEST_PCH "Precompile the headers of each test program" ON)
file(GLOB_RECURSE minnorm_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER minnorm_tests EXCLUDE REGEX "/consumer/")
set(minnorm_test_programs "")
foreach(src ${minnorm_tests})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  get_filename_component(dir ${rel} DIRECTORY)
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "/" "_" prefix "${dir}")
  file(STRINGS ${src} slow REGEX "^// label: slow")
  if(slow AND MINNORM_SANITIZE)
    continue()  # the sanitized run skips slow tests, so do not spend its build time on them
  endif()
  set(program tests_${prefix})
  file(STRINGS ${src} includes REGEX "#include [<\"]minnorm(/rabbit|_experiments|_bullet)/")
  foreach(part rabbit experiments bullet)
    if(includes MATCHES "minnorm(/${part}|_${part})/")
      string(APPEND program _${part})
    endif()
  endforeach()
  if(includes MATCHES "${MINNORM_RABBIT_REPORTS_REGEX}")
    string(APPEND program _rabbit_reports)
  endif()
  file(STRINGS ${src} directives REGEX "^#(define|undef|include)")
  set(preamble "")
  foreach(line ${directives})
    if(line MATCHES "^#include")
      break()
    endif()
    string(APPEND preamble "${line}\n")
  endforeach()
  if(preamble)
    string(MD5 hash "${preamble}")
    string(SUBSTRING ${hash} 0 8 hash)
    string(APPEND program _configured_${hash})
  endif()
  if(NOT program IN_LIST minnorm_test_programs)
    list(APPEND minnorm_test_programs ${program})
    set(${program}_prefix ${prefix})
    set(${program}_sources "")
    set(${program}_names "")
    set(${program}_headers "")
  endif()
  list(APPEND ${program}_sources ${src})
  list(APPEND ${program}_names ${name})
  if(NOT preamble)
    file(STRINGS ${src} headers REGEX "^#include [<\"]")
    foreach(header ${headers})
      string(REGEX REPLACE "^#include [<\"]([^>\"]+)[>\"].*" "<\\1>" header "${header}")
      if(NOT header IN_LIST ${program}_headers)
        list(APPEND ${program}_headers ${header})
      endif()
    endforeach()
  endif()
  set_property(SOURCE ${src} APPEND PROPERTY COMPILE_DEFINITIONS main=minnorm_test_main_${name})
  set(${name}_${prefix}_slow "${slow}")
endforeach()
# The namespaces our headers (and the tests' shared headers) declare: their inline code is in every file that
# includes them, so one_definition.cmake lets them be defined more than once.
file(GLOB_RECURSE minnorm_headers CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/include/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
set(minnorm_header_namespaces "")
foreach(header ${minnorm_headers})
  file(STRINGS ${header} declared REGEX "^namespace [A-Za-z_][A-Za-z_0-9]*")
  foreach(line ${declared})
    string(REGEX REPLACE "^namespace ([A-Za-z_][A-Za-z_0-9]*).*" "\\1" namespace "${line}")
    list(APPEND minnorm_header_namespaces ${namespace})
  endforeach()
endforeach()
list(REMOVE_DUPLICATES minnorm_header_namespaces)
foreach(program ${minnorm_test_programs})
  set(prefix ${${program}_prefix})
  set(declarations "")
  set(table "")
  foreach(name ${${program}_names})
    string(APPEND declarations "int minnorm_test_main_${name}();\n")
    string(APPEND table "    {\"${name}\", minnorm_test_main_${name}},\n")
  endforeach()
  set(dispatcher ${CMAKE_CURRENT_BINARY_DIR}/${program}_main.cpp)
  # file(CONFIGURE) rewrites the file only when its text changes, so a re-configure does not relink every program.
  file(CONFIGURE OUTPUT ${dispatcher} @ONLY CONTENT "\
// Generated by tests/CMakeLists.txt: `${program} NAME` runs the test file NAME.cpp (its main, renamed).
#include <cstdio>
#include <cstring>

${declarations}
int main(int argc, char** argv) {
  struct Test {
    const char* name;
    int (*run)();
  };
  static const Test tests[] = {
${table}  };
  if (argc == 2)
    for (const Test& t : tests)
      if (std::strcmp(argv[1], t.name) == 0) return t.run();
  std::fprintf(stderr, \"usage: %s TEST, one of:\", argv[0]);
  for (const Test& t : tests) std::fprintf(stderr, \" %s\", t.name);
  std::fprintf(stderr, \"\\n\");
  return 2;
}
")
  add_executable(${program} ${${program}_sources} ${dispatcher})
  target_include_directories(${program} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  list(GET ${program}_sources 0 first)
  minnorm_link_for_source(${program} ${first})  # the same parts for every file of the program
  # Every header the program's files include, parsed once into a precompiled header: parsing Eigen, the standard
  # library and our headers and instantiating their templates is about 40% of a test file's CPU time (clang 14,
  # learn/oracle_test.cpp: 13.5 of 34.8 s; with the header precompiled, -fpch-instantiate-templates being CMake's
  # default with clang, the file takes 25.6 s). So each file also sees the headers its folder's other files
  # include. Not for a program whose files configure the headers first (the precompiled header would come before
  # their #define), nor with MINNORM_TEST_PCH off.
  # Clang only: GCC refuses a precompiled header whose macros differ from the file's (each file's -Dmain), warns
  # (-Winvalid-pch) and parses the headers anyway.
  if(MINNORM_TEST_PCH AND ${program}_headers AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_precompile_headers(${program} PRIVATE ${${program}_headers})
  endif()
  add_custom_command(TARGET ${program} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DOBJECTS=$<TARGET_OBJECTS:${program}>"
            -DPROGRAM=$<TARGET_FILE:${program}> "-DNAMESPACES=${minnorm_header_namespaces}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/one_definition.cmake VERBATIM)
  if(NOT ${program}_SKIPPED)
    foreach(name ${${program}_names})
      add_test(NAME ${prefix}/${name} COMMAND ${program} ${name})
      if(${name}_${prefix}_slow)
        set_tests_properties(${prefix}/${name} PROPERTIES LABELS slow)
      endif()
    endforeach()
  endif()
endforeach()

# Concepts are the contract: a type missing a member is refused by the concept's name (and its conforming twin
# compiles): a system without dynamics(x, u), a learner without env_steps(), a linear policy without theta().
function(minnorm_concept_test name concept source)
  add_test(NAME concepts/${name}
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE=${PROJECT_SOURCE_DIR}/include
            "-DEIGEN=$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>" -DCONCEPT=${concept}
            -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/concepts/${source}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/concepts/expect_compile_fail.cmake)
endfunction()
minnorm_concept_test(missing_member_refused ControlAffineSystem system.cpp)
minnorm_concept_test(learner_missing_member_refused Learner learner.cpp)
minnorm_concept_test(policy_missing_member_refused LinearInParameters linear_policy.cpp)

# The repository stands alone: no file points outside it (to notes, folders or a tracker a reader does not have)
# or to a docs/ path, markdown link target or README section that does not exist; and that check can fail.
add_test(NAME repo/no_outside_pointers
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/repo/no_outside_pointers.cmake)
add_test(NAME repo/no_outside_pointers_catches
  COMMAND ${CMAKE_COMMAND} -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/repo_plants
          -P ${CMAKE_CURRENT_SOURCE_DIR}/repo/no_outside_pointers_catches.cmake)
# One namespace per folder (docs/architecture.md, "Namespaces"), and that check can fail.
add_test(NAME repo/namespaces
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/repo/namespaces.cmake)
add_test(NAME repo/namespaces_catches
  COMMAND ${CMAKE_COMMAND} -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/repo_namespaces
          -P ${CMAKE_CURRENT_SOURCE_DIR}/repo/namespaces_catches.cmake)
# The tree follows .clang-format, checked with the clang-format it was written for (major version 14, Debian's
# clang-format package on bookworm; setup.sh test installs it): another version lays code out otherwise.
find_program(MINNORM_CLANG_FORMAT NAMES clang-format-14 clang-format)
set(minnorm_clang_format_ok OFF)
if(MINNORM_CLANG_FORMAT)
  execute_process(COMMAND ${MINNORM_CLANG_FORMAT} --version OUTPUT_VARIABLE minnorm_cf_version ERROR_QUIET)
  if(minnorm_cf_version MATCHES "version 14\\.")
    set(minnorm_clang_format_ok ON)
  endif()
endif()
if(minnorm_clang_format_ok)
  add_test(NAME repo/clang_format
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${MINNORM_CLANG_FORMAT}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/repo/clang_format.cmake)
  add_test(NAME repo/clang_format_catches
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/repo_format
            -DCLANG_FORMAT=${MINNORM_CLANG_FORMAT} -P ${CMAKE_CURRENT_SOURCE_DIR}/repo/clang_format_catches.cmake)
else()
  message(STATUS "minnorm: clang-format 14 not found: the layout test repo/clang_format is not registered")
endif()

# Packaging cannot rot: install to a scratch prefix, then configure and build a consumer with
# find_package, and another with add_subdirectory.
add_test(NAME packaging/find_package
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
          -DMODE=find_package -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
add_test(NAME packaging/add_subdirectory
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_subdir
          -DMODE=add_subdirectory -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(packaging/find_package packaging/add_subdirectory PROPERTIES TIMEOUT 300)
# What `cmake --install` gives a user of the compiled parts: needs the whole build (it installs every app).
if(TARGET minnorm_bullet AND MINNORM_BUILD_APPS AND TARGET simulate_rabbit)
  add_test(NAME packaging/installed_bullet
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_installed -DCXX=${CMAKE_CXX_COMPILER}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_installed.cmake)
  set_tests_properties(packaging/installed_bullet PROPERTIES TIMEOUT 300)
endif()

# libFuzzer targets (clang only): tests/fuzz/CMakeLists.txt, built with -DMINNORM_FUZZ=ON.
if(MINNORM_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

# Bad input to the apps: a one-line error and exit code 2.
if(MINNORM_BUILD_APPS)
  set(minnorm_bad_inputs
    "train_pendulum|--bogus"
    "train_pendulum|--epochs|abc"
    "train_pendulum|--lambda|-1"
    "train_pendulum|--learner|sgd"
    "train_pendulum|--learner|pg|--rollouts|51"
    "train_pendulum|--out|/proc/minnorm_no_such_dir"
    "train_rabbit|--bogus"
    "train_rabbit|--lambda|-1"
    "train_rabbit|--torque-limit|0"
    "train_rabbit|--mass-min|1.5|--mass-max|0"
    "walk_study|--mass-min|2|--mass-max|1.5"
    "simulate_rabbit|--controller|learned|--policy|/nonexistent/policy.ckpt"
    "simulate_rabbit|--controller|learned"
    "simulate_rabbit|--mass-scale|abc"
    "robustness_rabbit|--bogus"
    "robustness_rabbit|--threads|0"
    "bench_controllers|--bogus"
    "bench_controllers|--policy|/nonexistent/policy.ckpt"
    "compare_learners|--bogus"
    "compare_learners|--learners|pg,sgd"
    "compare_learners|--seeds|0"
    "compare_learners|--data-seconds|0.01"
    "train_pendulum|--evaluate|/nonexistent/policy.ckpt"
    "train_pendulum|--preset|fast")
  set(i 0)
  foreach(case ${minnorm_bad_inputs})
    string(REPLACE "|" ";" args "${case}")
    list(POP_FRONT args app)
    if(TARGET ${app} AND NOT ${app}_SKIPPED)
      math(EXPR i "${i} + 1")
      add_test(NAME apps/${app}_bad_input_${i}
        COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:${app}>;${args}" -DEXPECTED=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit.cmake)
    endif()
  endforeach()
endif()

# Bad input is refused before any work with one line (exit 2), write errors exit 1 naming the path.
# minnorm_app_test(NAME n APP app EXPECTED code [PATTERN regex] [ABSENT paths] [EXISTS paths] [MAX_SECONDS s]
#                  [SCRIPT s.cmake] [VARS -Dk=v...] ARGS args...): runs in a fresh work folder (relative paths
# in ABSENT / EXISTS and in ARGS are inside it).
function(minnorm_app_test)
  cmake_parse_arguments(T "" "NAME;APP;EXPECTED;PATTERN;MAX_SECONDS;SCRIPT" "ABSENT;EXISTS;VARS;ARGS" ${ARGN})
  if(NOT TARGET ${T_APP} OR ${T_APP}_SKIPPED)
    return()
  endif()
  if(NOT T_SCRIPT)
    set(T_SCRIPT expect_exit.cmake)
  endif()
  set(vars -DEXPECTED=${T_EXPECTED} -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/app_tests/${T_NAME})
  if(DEFINED T_PATTERN)
    list(APPEND vars "-DPATTERN=${T_PATTERN}")
  endif()
  if(T_MAX_SECONDS)
    list(APPEND vars -DMAX_SECONDS=${T_MAX_SECONDS})
  endif()
  string(REPLACE ";" "\\;" absent "${T_ABSENT}")
  string(REPLACE ";" "\\;" exists "${T_EXISTS}")
  add_test(NAME apps/${T_NAME}
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:${T_APP}>;${T_ARGS}" ${vars} "-DABSENT=${absent}" "-DEXISTS=${exists}"
            ${T_VARS} -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/${T_SCRIPT})
endfunction()
if(MINNORM_BUILD_APPS)
  set(sac_tiny --updates 1 --repeats 1 --env-steps 1 --scalar float)
  # --json is checked before the run, its folders are made, the program is named without its folder.
  minnorm_app_test(NAME bench_sac_json_unwritable APP bench_sac EXPECTED 2
    PATTERN "^bench_sac: error: --json: cannot write '/proc/minnorm_no_such_file'" ARGS ${sac_tiny} --json /proc/minnorm_no_such_file)
  minnorm_app_test(NAME bench_sac_json_folders APP bench_sac EXPECTED 0 EXISTS a/b/figures.json
    ARGS ${sac_tiny} --json a/b/figures.json)
  minnorm_app_test(NAME train_swingup_program_name APP train_swingup EXPECTED 2
    PATTERN "^train_swingup: error: unknown flag '--bogus'" ARGS --bogus)
  # A write error is exit 1 with the path.
  if(EXISTS /dev/full)
    minnorm_app_test(NAME bench_sac_json_full APP bench_sac EXPECTED 1
      PATTERN "^bench_sac: error: cannot write '/dev/full'" ARGS ${sac_tiny} --json /dev/full)
  endif()
  # Checkpoints are read with a bound.
  minnorm_app_test(NAME simulate_rabbit_policy_directory APP simulate_rabbit EXPECTED 2 ABSENT out
    PATTERN "--policy: checkpoint '/': is a directory" ARGS --controller learned --policy / --out out)
  if(EXISTS /dev/zero)
    minnorm_app_test(NAME simulate_rabbit_policy_dev_zero APP simulate_rabbit EXPECTED 2 ABSENT out
      PATTERN "checkpoint '/dev/zero': not a minnorm checkpoint" ARGS --controller learned --policy /dev/zero --out out)
    minnorm_app_test(NAME simulate_rabbit_gait_dev_zero APP simulate_rabbit EXPECTED 2 ABSENT out
      PATTERN "^simulate_rabbit: error: /dev/zero: larger than the 16 MB limit" ARGS --gait /dev/zero --out out)
  endif()
  # List flags parse like single ones, with ranges, before any work (1e308 used to train, then exit 3).
  set(n 0)
  foreach(case "1e308|1e308 is out of range" "0x10|'0x10' is not a valid number" " 1e-3|' 1e-3' is not a valid number"
               "1e-3,0.001|0.001 is listed twice")
    string(REPLACE "|" ";" case "${case}")
    list(GET case 0 value)
    list(GET case 1 pattern)
    math(EXPR n "${n} + 1")
    minnorm_app_test(NAME robustness_rabbit_q_levels_${n} APP robustness_rabbit EXPECTED 2 ABSENT out MAX_SECONDS 10
      PATTERN "--q-levels: ${pattern}" ARGS --q-levels ${value} --out out)
  endforeach()
  # Repeated flags, a flag where a value belongs, repeated list entries.
  minnorm_app_test(NAME compare_learners_repeated_learner APP compare_learners EXPECTED 2 ABSENT out
    PATTERN "--learners: 'fit' is listed twice" ARGS --learners fit,fit --out out)
  minnorm_app_test(NAME simulate_rabbit_repeated_flag APP simulate_rabbit EXPECTED 2 ABSENT out
    PATTERN "--steps is given more than once" ARGS --steps 1 --steps 2 --out out)
  minnorm_app_test(NAME train_pendulum_repeated_flag APP train_pendulum EXPECTED 2 ABSENT out
    PATTERN "--epochs is given more than once" ARGS --epochs 1 --epochs=2 --out out)
  minnorm_app_test(NAME simulate_rabbit_flag_as_value APP simulate_rabbit EXPECTED 2 ABSENT --quiet
    PATTERN "--out needs a value, got the flag '--quiet'" ARGS --steps 1 --out --quiet)
  # lambda is refused outside the range --help prints, before any folder exists; its top end trains.
  minnorm_app_test(NAME train_pendulum_lambda_range APP train_pendulum EXPECTED 2 ABSENT out
    PATTERN "--lambda" ARGS --lambda 1e9 --out out)
  minnorm_app_test(NAME train_pendulum_lambda_max APP train_pendulum EXPECTED 0 EXISTS out/summary.json
    ARGS --lambda 1e8 --epochs 2 --rollouts 20 --centres 8 --test-states 200 --oracle-states 200
         --stabilize-states 2 --quiet --out out)
  # --preset=paper sets pg's defaults as --preset paper does: pg refuses an odd --rollouts (the fit learner would not).
  minnorm_app_test(NAME train_pendulum_preset_equals APP train_pendulum EXPECTED 2 ABSENT out
    PATTERN "--rollouts must be even for pg" ARGS --preset=paper --rollouts 51 --out out)
  minnorm_app_test(NAME walk_study_repeated_controller APP walk_study EXPECTED 2 ABSENT out
    PATTERN "'nominal' is listed twice" ARGS --controllers nominal,nominal --out out)
  minnorm_app_test(NAME walk_study_learned_needs_policy APP walk_study EXPECTED 2 ABSENT out
    PATTERN "needs --policy" ARGS --controllers learned --out out)
  minnorm_app_test(NAME reproduce_paper_bad_flag APP reproduce_paper EXPECTED 2 ABSENT docs
    PATTERN "--walk-starts" ARGS --walk-starts 0 --out docs)
  # A usage error creates no output folder.
  minnorm_app_test(NAME simulate_rabbit_usage_no_folder APP simulate_rabbit EXPECTED 2 ABSENT out
    PATTERN "--controller learned needs --policy FILE" ARGS --controller learned --out out)
  # Every RABBIT app reads --model; model files of 100,000 elements (links or attributes) are refused quickly
  # (measured 0.3 to 0.6 s; the bound leaves room for a busy machine).
  foreach(app simulate_rabbit train_rabbit robustness_rabbit bench_rabbit bench_controllers)
    minnorm_app_test(NAME ${app}_model_missing APP ${app} EXPECTED 2 ABSENT out
      PATTERN "^${app}: error: /nonexistent/rabbit.urdf: cannot open file" ARGS --model /nonexistent/rabbit.urdf --out out)
    minnorm_app_test(NAME ${app}_gait_bad APP ${app} EXPECTED 2 ABSENT out
      PATTERN "rabbit.urdf:1: unknown key '<.xml'" ARGS --gait ${PROJECT_SOURCE_DIR}/models/rabbit.urdf --out out)
  endforeach()
  foreach(kind links attributes)
    set(pattern "links.urdf:2: link 'l0_0': not part of the RABBIT model")
    if(kind STREQUAL "attributes")
      set(pattern "attributes.urdf:1: robot: <robot>: unsupported attribute 'a0_0'")
    endif()
    minnorm_app_test(NAME simulate_rabbit_model_100k_${kind} APP simulate_rabbit EXPECTED 2 ABSENT out MAX_SECONDS 3
      SCRIPT big_model.cmake VARS -DKIND=${kind} -DDIR=${CMAKE_CURRENT_BINARY_DIR}/big_models PATTERN "${pattern}"
      ARGS --out out)
  endforeach()
endif()
# Hostile input found by trying many inputs: each refused with one line and exit 2 before any work (or accepted).
if(MINNORM_BUILD_APPS)
  # --evaluate takes its settings from the file: an empty value, or a training flag beside it, is refused.
  minnorm_app_test(NAME train_pendulum_evaluate_empty APP train_pendulum EXPECTED 2 ABSENT out out/pendulum
    PATTERN "^train_pendulum: error: --evaluate: empty value$" ARGS --evaluate= --out out)
  minnorm_app_test(NAME train_pendulum_evaluate_training_flag APP train_pendulum EXPECTED 2 ABSENT out
    PATTERN "--epochs does not apply with --evaluate" ARGS --evaluate /nonexistent.ckpt --epochs 7 --out out)
  minnorm_app_test(NAME train_pendulum_evaluate_learner_flag APP train_pendulum EXPECTED 2 ABSENT out
    PATTERN "--learner does not apply with --evaluate" ARGS --learner sac --evaluate /nonexistent.ckpt --out out)
  # The data budget's epoch count is computed in double and bounded (it overflowed an int and ran 0 s of data).
  minnorm_app_test(NAME compare_learners_data_seconds_overflow APP compare_learners EXPECTED 2 ABSENT out
    MAX_SECONDS 10 PATTERN "--data-seconds: 858993 s at --rollouts 2 and --dt 0.0001 is 4.29497e\\+09 epochs"
    ARGS --data-seconds 858993.4596 --rollouts 2 --dt 0.0001 --out out)
  # --snapshots is checked before the training, not after it.
  if(EXISTS /dev/full)
    minnorm_app_test(NAME train_rabbit_snapshots_dev_full APP train_rabbit EXPECTED 2 ABSENT out MAX_SECONDS 10
      PATTERN "^train_rabbit: error: --snapshots: cannot create directory '/dev/full'"
      ARGS --snapshots /dev/full --out out)
  endif()
  minnorm_app_test(NAME train_rabbit_snapshots_under_file APP train_rabbit EXPECTED 2 ABSENT out MAX_SECONDS 10
    PATTERN "--snapshots: cannot create directory" ARGS --snapshots ${PROJECT_SOURCE_DIR}/README.md/snaps --out out)
  # A policy that no listed controller walks is refused (it used to be ignored, exit 0).
  minnorm_app_test(NAME walk_study_policy_unused APP walk_study EXPECTED 2 ABSENT out MAX_SECONDS 10
    PATTERN "--policy is given but --controllers has no 'learned'" ARGS --policy /nonexistent.ckpt
    --controllers nominal --out out)
  # Hostile copies of the model and gait files (tests/apps/hostile_file.cmake).
  # (In PATTERN, "." stands for "[": a bracket in a CMake list argument would swallow the arguments after it.)
  minnorm_app_test(NAME simulate_rabbit_model_control_chars APP simulate_rabbit EXPECTED 2 ABSENT out MAX_SECONDS 10
    SCRIPT hostile_file.cmake PATTERN "control.urdf:[0-9]+: link 'extra\\\\nline\\\\x1b.31m': not part of"
    VARS -DKIND=urdf_control -DSOURCE=${PROJECT_SOURCE_DIR}/models/rabbit.urdf -DFLAG=--model
         -DDIR=${CMAKE_CURRENT_BINARY_DIR}/hostile/urdf_control ARGS --out out)
  minnorm_app_test(NAME simulate_rabbit_gait_degenerate_phase APP simulate_rabbit EXPECTED 2 ABSENT out MAX_SECONDS 10
    SCRIPT hostile_file.cmake PATTERN "ulp_gait.txt:8: theta_plus 2.9033238789386053 must exceed theta_minus"
    VARS -DKIND=gait_ulp -DSOURCE=${PROJECT_SOURCE_DIR}/models/rabbit_gait.txt -DFLAG=--gait
         -DDIR=${CMAKE_CURRENT_BINARY_DIR}/hostile/gait_ulp ARGS --out out)
  minnorm_app_test(NAME simulate_rabbit_gait_bom APP simulate_rabbit EXPECTED 0 EXISTS out/summary.json MAX_SECONDS 60
    SCRIPT hostile_file.cmake
    VARS -DKIND=gait_bom -DSOURCE=${PROJECT_SOURCE_DIR}/models/rabbit_gait.txt -DFLAG=--gait
         -DDIR=${CMAKE_CURRENT_BINARY_DIR}/hostile/gait_bom ARGS --steps 1 --quiet --out out)
  # A FIFO without a writer is read as empty at once, not waited on.
  foreach(case "train_pendulum|--evaluate|--evaluate: checkpoint '.*pipe': file is too short"
               "simulate_rabbit|--model|pipe:1: no root element" "simulate_rabbit|--gait|pipe:")
    string(REPLACE "|" ";" case "${case}")
    list(GET case 0 app)
    list(GET case 1 flag)
    list(GET case 2 pattern)
    string(REPLACE "--" "" name ${flag})
    minnorm_app_test(NAME ${app}_${name}_fifo APP ${app} EXPECTED 2 ABSENT out MAX_SECONDS 10 SCRIPT hostile_file.cmake
      PATTERN "${pattern}" VARS -DKIND=fifo -DFLAG=${flag} -DDIR=${CMAKE_CURRENT_BINARY_DIR}/hostile/fifo_${app}${flag}
      ARGS --out out)
  endforeach()
endif()
if(MINNORM_BUILD_APPS)
  # The noise and filter flags are refused when negative, not finite or too large (exit 2, one line, no output folder).
  set(n 0)
  foreach(case "q-noise|-0.01|-0.01 is out of range" "qdot-noise|nan|'nan' is not finite"
               "u-noise|inf|'inf' is not finite" "q-noise|2|2 is out of range" "noise-seed|-1|-1 is out of range"
               "obs-filter-hz|-1|-1 is out of range" "obs-filter-hz|501|501 is out of range")
    string(REPLACE "|" ";" case "${case}")
    list(GET case 0 flag)
    list(GET case 1 value)
    list(GET case 2 pattern)
    math(EXPR n "${n} + 1")
    foreach(app simulate_rabbit walk_study)
      minnorm_app_test(NAME ${app}_noise_flag_${n} APP ${app} EXPECTED 2 ABSENT out MAX_SECONDS 10
        PATTERN "^${app}: error: --${flag}: ${pattern}" ARGS --${flag} ${value} --out out)
    endforeach()
  endforeach()
  foreach(value -1 501)
    minnorm_app_test(NAME robustness_rabbit_obs_filter_${value} APP robustness_rabbit EXPECTED 2 ABSENT out
      MAX_SECONDS 10 PATTERN "^robustness_rabbit: error: --obs-filter-hz: ${value} is out of range"
      ARGS --obs-filter-hz ${value} --out out)
  endforeach()
  # A residual bound with nothing learned to walk would be ignored: refused.
  minnorm_app_test(NAME simulate_rabbit_residual_limit_unused APP simulate_rabbit EXPECTED 2 ABSENT out
    PATTERN "--residual-limit needs --controller learned" ARGS --residual-limit 80 --out out)
  minnorm_app_test(NAME walk_study_residual_limit_unused APP walk_study EXPECTED 2 ABSENT out
    PATTERN "--residual-limit is given but --controllers has no 'learned'" ARGS --controllers true
    --residual-limit 80 --out out)
  minnorm_app_test(NAME train_rabbit_gait_starts_too_many APP train_rabbit EXPECTED 2 ABSENT out
    PATTERN "gait_starts 9 exceeds the 8 selection starts" ARGS --gait-starts 9 --out out)
  # --restarts: the screening flags need it, one run's snapshots do not go with it, and at least one run.
  minnorm_app_test(NAME train_rabbit_screen_without_restarts APP train_rabbit EXPECTED 2 ABSENT out MAX_SECONDS 10
    PATTERN "--screen-starts and --screen-steps need --restarts above 1" ARGS --screen-steps 50 --out out)
  minnorm_app_test(NAME train_rabbit_restarts_snapshots APP train_rabbit EXPECTED 2 ABSENT out MAX_SECONDS 10
    PATTERN "--snapshots keeps the snapshots of one run, not of --restarts 3" ARGS --restarts 3 --snapshots snaps
    --out out)
  minnorm_app_test(NAME train_rabbit_restarts_seed_overflow APP train_rabbit EXPECTED 2 ABSENT out MAX_SECONDS 10
    PATTERN "--seed 9223372036854775807 with --restarts 2: the last run's seed would pass" ARGS --seed
    9223372036854775807 --restarts 2 --out out)
  minnorm_app_test(NAME train_rabbit_restarts_zero APP train_rabbit EXPECTED 2 ABSENT out MAX_SECONDS 10
    PATTERN "^train_rabbit: error: --restarts: 0 is out of range" ARGS --restarts 0 --out out)
  minnorm_app_test(NAME train_rabbit_eval_walk_too_short_for_gait APP train_rabbit EXPECTED 2 ABSENT out
    PATTERN "selection walks of 5 steps are too short to judge a gait walk" ARGS --eval-walk 5 --out out)
  minnorm_app_test(NAME walk_study_u_noise_negative APP walk_study EXPECTED 2 ABSENT out
    PATTERN "--u-noise: -1 is out of range" ARGS --u-noise -1 --out out)
  minnorm_app_test(NAME simulate_rabbit_qdot_noise_negative APP simulate_rabbit EXPECTED 2 ABSENT out
    PATTERN "--qdot-noise: -0.5 is out of range" ARGS --qdot-noise -0.5 --out out)
endif()
if(MINNORM_BUILD_APPS AND TARGET simulate_rabbit AND NOT simulate_rabbit_SKIPPED)
  add_test(NAME apps/simulate_rabbit_noise_flags
    COMMAND ${CMAKE_COMMAND} -DSIMULATE=$<TARGET_FILE:simulate_rabbit>
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/rabbit_noise_flags
            -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/rabbit_noise_flags.cmake)
  add_test(NAME apps/simulate_rabbit_model_flag
    COMMAND ${CMAKE_COMMAND} -DSIMULATE=$<TARGET_FILE:simulate_rabbit> -DMODELS=${PROJECT_SOURCE_DIR}/models
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/rabbit_model_flag -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/rabbit_model_flag.cmake)
endif()
# A run whose flags ask for more memory than --max-memory-gb (default 4) is refused before any work with the
# estimate (it used to grow to many GB, or end in std::bad_alloc).
if(MINNORM_BUILD_APPS)
  set(memory_pattern "needs about .+ GB of memory, more than --max-memory-gb 4 \\(raise it")
  minnorm_app_test(NAME train_pendulum_memory_centres APP train_pendulum EXPECTED 2 ABSENT out MAX_SECONDS 10
    PATTERN "^train_pendulum: error: --learner fit --basis structured --centres 20000 .*${memory_pattern}"
    ARGS --learner fit --centres 20000 --out out)
  minnorm_app_test(NAME train_pendulum_memory_epochs APP train_pendulum EXPECTED 2 ABSENT out MAX_SECONDS 10
    PATTERN "--epochs 1000000 .*${memory_pattern}" ARGS --learner fit --epochs 1000000 --out out)
  minnorm_app_test(NAME train_pendulum_memory_pg_epochs APP train_pendulum EXPECTED 2 ABSENT out MAX_SECONDS 10
    PATTERN "--learner pg --basis rbf --centres 500 --epochs 1000000 .*${memory_pattern}"
    ARGS --preset paper --epochs 1000000 --out out)
  minnorm_app_test(NAME three_link_arm_memory_centres APP three_link_arm EXPECTED 2 MAX_SECONDS 10
    PATTERN "^three_link_arm: error: --centres 2000 --epochs 1 ${memory_pattern}" ARGS --centres 2000 --epochs 1)
  minnorm_app_test(NAME compare_learners_memory_centres APP compare_learners EXPECTED 2 ABSENT out MAX_SECONDS 10
    PATTERN "^compare_learners: error: one run at --centres 20000 and 1200 epochs ${memory_pattern}"
    ARGS --centres 20000 --out out)
  minnorm_app_test(NAME train_swingup_memory_network APP train_swingup EXPECTED 2 ABSENT out MAX_SECONDS 10
    PATTERN "^train_swingup: error: --hidden 4096 --layers 8 ${memory_pattern}" ARGS --hidden 4096 --layers 8 --out out)
endif()
# A run's files are published together: one that fails to publish leaves every old file (exit 1 naming the path),
# and what a dead process left in the folder (a "<file>.tmp.<pid>", a staging folder) is removed by the next run.
if(MINNORM_BUILD_APPS)
  set(pendulum_tiny --epochs 20 --oracle-states 200 --test-states 200 --stabilize-states 1 --centres 8 --quiet)
  minnorm_app_test(NAME train_pendulum_publish_conflict APP train_pendulum EXPECTED 1 SCRIPT old_outputs.cmake
    PATTERN "^train_pendulum: error: cannot write 'out/trajectories.svg': is a directory$"
    VARS -DCONFLICT=trajectories.svg ARGS ${pendulum_tiny} --out out)
  minnorm_app_test(NAME train_pendulum_dead_leftovers_removed APP train_pendulum EXPECTED 0 SCRIPT old_outputs.cmake
    ARGS ${pendulum_tiny} --out out)
  minnorm_app_test(NAME bench_rabbit_dead_leftovers_removed APP bench_rabbit EXPECTED 0 SCRIPT old_outputs.cmake
    ARGS --periods 100 --repeats 1 --out out)
  minnorm_app_test(NAME compare_learners_publish_conflict APP compare_learners EXPECTED 1 SCRIPT old_outputs.cmake
    PATTERN "^compare_learners: error: cannot write 'out/compare_learners.svg': is a directory$"
    VARS -DCONFLICT=compare_learners.svg ARGS --data-seconds 2 --dt 0.05 --lambda 10 --seeds 1 --centres 8
    --test-states 100 --oracle-states 100 --eval-states 50 --curve-points 2 --learners fit --quiet --out out)
endif()
# An interrupted run (killed) leaves the previous run's outputs as they were.
if(MINNORM_BUILD_APPS AND TARGET train_swingup)
  add_test(NAME apps/train_swingup_interrupted
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:train_swingup> "-DFIRST=--env-steps;1500;--quiet"
            "-DSECOND=--env-steps;10000000;--eval-every;100;--quiet" -DTIMEOUT=4
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/interrupted_swingup -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/interrupted_run.cmake)
endif()
if(MINNORM_BUILD_APPS AND TARGET train_rabbit AND NOT train_rabbit_SKIPPED)
  add_test(NAME apps/train_rabbit_interrupted
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:train_rabbit> "-DFIRST=--env-steps;1500;--eval-steps;2;--eval-interval;100000;--quiet"
            "-DSECOND=--env-steps;10000000;--eval-interval;100;--quiet" -DTIMEOUT=6
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/interrupted_rabbit -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/interrupted_run.cmake)
endif()

# Smoke runs of the apps with small budgets (examples that cannot rot).
if(MINNORM_BUILD_APPS AND TARGET train_pendulum AND NOT train_pendulum_SKIPPED)
  add_test(NAME apps/train_pendulum_smoke
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:train_pendulum>;--epochs;60;--oracle-states;300;--test-states;2000;--stabilize-states;3;--centres;8;--quiet"
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke_pendulum
            "-DFILES=summary.json;controller_eval.csv;learning_curve.csv;learning_curve.svg;trajectories.csv;trajectories.svg;policy.ckpt"
            "-DKEYS=R;R_total;violation_fraction;stabilized_fraction;loss;oracle_loss;loss_gap;R_model_only;R_total_model_only;violation_fraction_model_only;stabilized_fraction_model_only;R_oracle;R_total_oracle;data_seconds;env_steps;wall_seconds;learner;basis;seed;rbf;lambda;dt;converged_fraction;figure_max_q_deviation;policy_file"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/smoke.cmake)
endif()
if(MINNORM_BUILD_APPS AND TARGET compare_learners AND NOT compare_learners_SKIPPED)
  add_test(NAME apps/compare_learners_smoke
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:compare_learners>;--data-seconds;10;--dt;0.05;--lambda;10;--seeds;2;--centres;20;--test-states;500;--oracle-states;300;--eval-states;200;--curve-points;4;--closed-loop-starts;2;--quiet"
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke_compare_learners
            "-DFILES=summary.json;compare_learners.csv;compare_learners.svg"
            "-DKEYS=seeds;data_seconds;wall_seconds;cpu_seconds;oracle_loss;R_total_oracle;pg_rbf;ars_structured;sac_rbf;fit_rbf;R_total_median;loss_gap_median;paper_R"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/smoke.cmake)
endif()
if(MINNORM_BUILD_APPS AND TARGET train_swingup)
  add_test(NAME apps/train_swingup_smoke
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:train_swingup>;--env-steps;1500" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke_swingup
            "-DFILES=summary.json;learning_curve.csv;learning_curve.svg" "-DKEYS=eval_return_mean;eval_return_std;env_steps;wall_seconds"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/smoke.cmake)
endif()

# "Your own system": the three-link arm example learns a controller for its unknown payload (docs/tutorial.md).
if(MINNORM_BUILD_APPS AND TARGET three_link_arm)
  add_test(NAME apps/three_link_arm_stabilizes
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:three_link_arm>;--epochs;1000;--starts;50" -DMIN_LEARNED=0.9
            -DMAX_MODEL_ONLY=0.5 -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/three_link_arm.cmake)
  set_tests_properties(apps/three_link_arm_stabilizes PROPERTIES TIMEOUT 180)
  minnorm_app_test(NAME three_link_arm_bad_flag APP three_link_arm EXPECTED 2
    PATTERN "^three_link_arm: error: unknown flag '--bogus'" ARGS --bogus)
  minnorm_app_test(NAME three_link_arm_bad_payload APP three_link_arm EXPECTED 2 PATTERN "--payload" ARGS --payload -1)
endif()

# A sweep past one machine (docs/sweeps.md): 4 runs of train_pendulum merged by merge_summaries; bad input refused.
if(MINNORM_BUILD_APPS AND TARGET merge_summaries)
  if(TARGET train_pendulum AND NOT train_pendulum_SKIPPED)
    add_test(NAME apps/merge_summaries_sweep
      COMMAND ${CMAKE_COMMAND} -DTRAIN=$<TARGET_FILE:train_pendulum> -DMERGE=$<TARGET_FILE:merge_summaries>
              -DOUT=${CMAKE_CURRENT_BINARY_DIR}/merge_summaries_sweep
              -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/merge_summaries.cmake)
    set_tests_properties(apps/merge_summaries_sweep PROPERTIES TIMEOUT 300)
  endif()
  minnorm_app_test(NAME merge_summaries_missing_file APP merge_summaries EXPECTED 2 ABSENT out
    PATTERN "^merge_summaries: error: /nonexistent/summary.json: cannot open file$"
    ARGS /nonexistent/summary.json --out out)
  minnorm_app_test(NAME merge_summaries_missing_folder APP merge_summaries EXPECTED 2 ABSENT out
    PATTERN "^merge_summaries: error: ${PROJECT_SOURCE_DIR}/summary.json: cannot open file$"
    ARGS ${PROJECT_SOURCE_DIR} --out out)
  minnorm_app_test(NAME merge_summaries_not_json APP merge_summaries EXPECTED 2 ABSENT out
    PATTERN "README.md:1: expected a value, found '#'$" ARGS ${PROJECT_SOURCE_DIR}/README.md --out out)
  minnorm_app_test(NAME merge_summaries_no_runs APP merge_summaries EXPECTED 2 ABSENT out
    PATTERN "no run folders or summary files given" ARGS --out out)
  minnorm_app_test(NAME merge_summaries_x_without_y APP merge_summaries EXPECTED 2 ABSENT out
    PATTERN "--x needs --y" ARGS --x lambda ${PROJECT_SOURCE_DIR} --out out)
endif()

# The controller train_pendulum saves reproduces its own evaluation when train_pendulum --evaluate loads it.
if(MINNORM_BUILD_APPS AND TARGET train_pendulum AND NOT train_pendulum_SKIPPED)
  add_test(NAME apps/pendulum_policy_roundtrip
    COMMAND ${CMAKE_COMMAND} -DTRAIN=$<TARGET_FILE:train_pendulum> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/pendulum_roundtrip
            -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/pendulum_policy_roundtrip.cmake)
endif()

# The policy train_rabbit saves reproduces its own evaluation when simulate_rabbit loads it.
if(MINNORM_BUILD_APPS AND TARGET train_rabbit AND TARGET simulate_rabbit AND TARGET walk_study
   AND NOT train_rabbit_SKIPPED AND NOT simulate_rabbit_SKIPPED AND NOT walk_study_SKIPPED)
  add_test(NAME apps/rabbit_policy_roundtrip
    COMMAND ${CMAKE_COMMAND} -DTRAIN=$<TARGET_FILE:train_rabbit> -DSIMULATE=$<TARGET_FILE:simulate_rabbit>
            -DWALK_STUDY=$<TARGET_FILE:walk_study> -DSTEPS=4 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/rabbit_roundtrip
            -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/rabbit_policy_roundtrip.cmake)
endif()

# Checkpoint fixtures written by earlier versions (kept small: each under 100 KB).
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/learn/sac_checkpoint_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  MINNORM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/learn/data")

# Long tests first: without timings of its own (a fresh clone) ctest starts tests by COST, highest first, so the
# longest do not run alone at the end of a parallel run.
foreach(t packaging/find_package packaging/add_subdirectory apps/three_link_arm_stabilizes
          experiments/pendulum_experiment_test apps/train_rabbit_interrupted apps/compare_learners_smoke
          packaging/installed_bullet apps/pendulum_policy_roundtrip)
  if(TEST ${t})
    set_tests_properties(${t} PROPERTIES COST 100)
  endif()
endforeach()
