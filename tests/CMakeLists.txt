find_package(doctest REQUIRED)

# The test suites' own code is compiled at a low level: it checks, the libraries it calls do the
# work at the build's level (eomgen_core, the runtime at double). Under the sanitizers at -O0
# (clang++ compiled runtime/'s tree_test in 8 s instead of 20 at -O1), otherwise at -O1 (g++: 12 s
# instead of 16 at -O3).
if(EOMGEN_SANITIZE)
  set(eomgen_test_code_level -O0)
else()
  set(eomgen_test_code_level -O1)
endif()

# The random states of each numeric proof of a header or a regressor (support/proof_states.hpp):
# 1,000 in the build without the sanitizers, 100 under them, which check the code's paths, the
# same at every state of a straight-line header, at 50-400 times the cost of a state.
if(EOMGEN_SANITIZE)
  set(PROOF_STATES 100)
else()
  set(PROOF_STATES 1000)
endif()
add_compile_definitions(EOMGEN_PROOF_STATES=${PROOF_STATES})
# And the robots a loop over every robot of robots/ takes (support/robot_files.hpp).
if(EOMGEN_SANITIZE)
  add_compile_definitions(EOMGEN_TESTS_SANITIZED=1)
else()
  add_compile_definitions(EOMGEN_TESTS_SANITIZED=0)
endif()

add_library(eomgen_test_main OBJECT test_main.cpp)
target_link_libraries(eomgen_test_main PUBLIC doctest::doctest)
# The rigid-body properties the runtime's and the generator's suites check on every model
# (support/properties.hpp), compiled once, at -O1 in both builds: at the suites' -O0 under the
# sanitizers, the RK4 power balance over every robot of robots/ took 49 s instead of 6.
add_library(eomgen_test_properties OBJECT support/properties.cpp)
target_link_libraries(eomgen_test_properties PUBLIC doctest::doctest eomgen_runtime_double PRIVATE eomgen_warnings)
target_compile_options(eomgen_test_properties PRIVATE -O1)
target_include_directories(eomgen_test_properties PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The runtime's suites: the notes' examples, cross-checks between algorithms, properties, and the
# Modern Robotics facade against the textbook library's documented values.
add_executable(runtime_test spatial_test.cpp dynamics_test.cpp tree_test.cpp modern_robotics_test.cpp autodiff_test.cpp
                            regressor_test.cpp centroidal_test.cpp contact_test.cpp)
target_link_libraries(runtime_test PRIVATE eomgen_test_main eomgen_test_properties eomgen_runtime_double eomgen_warnings)
target_compile_options(runtime_test PRIVATE ${eomgen_test_code_level})
if(EOMGEN_PCH)
  target_precompile_headers(runtime_test PRIVATE <doctest/doctest.h> <Eigen/Dense> <random> <string> <vector> <eomgen/runtime.hpp>)
endif()
target_include_directories(runtime_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME runtime COMMAND runtime_test)
set_tests_properties(runtime PROPERTIES COST 16)

# Its own binary: it replaces the global operator new to count allocations.
add_executable(allocation_test allocation_test.cpp)
target_link_libraries(allocation_test PRIVATE eomgen_test_main eomgen_runtime_double eomgen_warnings)
target_include_directories(allocation_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME allocation COMMAND allocation_test)

# The installed package works from a separate project (find_package(eomgen), eomgen::runtime).
add_test(NAME installed_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)

# The generator's suites: descriptions (YAML, URDF), the Model, and the command line.
if(EOMGEN_BUILD_GENERATOR)
  file(GLOB generator_tests CONFIGURE_DEPENDS generator/*_test.cpp)
  # With the inputs the fuzz targets found (fuzz/regressions/), replayed through the same readers.
  add_executable(generator_test ${generator_tests} ${PROJECT_SOURCE_DIR}/fuzz/regression_test.cpp
                                ${PROJECT_SOURCE_DIR}/fuzz/readers.cpp)
  # yaml-cpp also reads tests/data/pinocchio's reference values (JSON, which is YAML) in pinocchio_test.cpp.
  find_package(yaml-cpp REQUIRED)
  # Logs simulated by MuJoCo, data eomgen did not compute, for identification's closed-loop tests
  # (support/mujoco_log.hpp), compiled once at the build's level: the simulation and the CSV of
  # 10,000 samples are the test's cost. And the program that writes them from a trajectory file.
  add_library(eomgen_test_mujoco_log OBJECT support/mujoco_log.cpp)
  target_link_libraries(eomgen_test_mujoco_log PUBLIC eomgen_core mujoco::mujoco PRIVATE eomgen_warnings)
  target_include_directories(eomgen_test_mujoco_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  add_executable(simulate_log tools/simulate_log.cpp)
  target_link_libraries(simulate_log PRIVATE eomgen_test_mujoco_log eomgen_warnings)
  # mujoco: the MJCF tests compare with MuJoCo's own kinematics (generator/mjcf_test.cpp).
  target_link_libraries(generator_test PRIVATE eomgen_test_main eomgen_test_properties eomgen_test_mujoco_log eomgen_core eomgen_runtime_double
                        eomgen_warnings yaml-cpp mujoco::mujoco)
  target_compile_options(generator_test PRIVATE ${eomgen_test_code_level})
  if(EOMGEN_PCH)
    target_precompile_headers(generator_test PRIVATE <doctest/doctest.h> <Eigen/Dense> <ginac/ginac.h> <fmt/format.h> <filesystem>
                              <fstream> <map> <random> <regex> <set> <sstream> <string> <vector> <model/model.hpp>
                              <description/load.hpp> <eomgen/runtime.hpp>)
  endif()
  target_include_directories(generator_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The lists of cmake/robot_files.cmake, as one string each (a ';' would split the definition).
  string(REPLACE ";" "," vendor_arms "${EOMGEN_VENDOR_ARMS}")
  string(REPLACE ";" "|" showcase_headers "${EOMGEN_SHOWCASE_HEADERS}")
  target_compile_definitions(generator_test PRIVATE EOMGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             EOMGEN_CLI="$<TARGET_FILE:eomgen>" EOMGEN_SIMULATE_LOG="$<TARGET_FILE:simulate_log>"
                             EOMGEN_VENDOR_ARMS="${vendor_arms}" EOMGEN_SHOWCASE_HEADERS="${showcase_headers}"
                             EOMGEN_CMAKE="${CMAKE_COMMAND}"
                             EOMGEN_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(generator_test eomgen simulate_log)
  # In three processes, so that ctest -j runs them side by side (under the sanitizers the suite
  # took 400 s in one): identification, printing, verification and the command line in one; every
  # robot, the other output languages and the report in another; the rest in the third.
  set(generator_second_half "*identify_test.cpp,*print_test.cpp,*verify_test.cpp,*cli_test.cpp,*singular_test.cpp")
  set(generator_third "*robots_test.cpp,*languages_test.cpp,*report_test.cpp")
  add_test(NAME generator COMMAND generator_test --test-suite-exclude=slow,regressor,hostile,long,mimic
           --source-file-exclude=${generator_second_half},${generator_third} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME generator_cli_print_identify
           COMMAND generator_test --test-suite-exclude=slow,regressor,hostile,long,mimic --source-file=${generator_second_half}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME generator_robots_languages_report
           COMMAND generator_test --test-suite-exclude=slow,regressor,hostile,long,mimic --source-file=${generator_third}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The hostile names and texts in every output language (compilers, Python, Octave, pdflatex), in
  # a process of their own beside the rest.
  add_test(NAME generator_hostile COMMAND generator_test --test-suite=hostile WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The headers of robots with coupled (mimic) joints, generated, compiled and run beside their
  # uncoupled robots' (generator/mimic_test.cpp): in a process of their own beside the rest.
  add_test(NAME generator_mimic COMMAND generator_test --test-suite=mimic WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # In the build without the sanitizers: a 100-joint chain's structured form against the runtime,
  # which proves the DAG's scale (any joint count), and the cases that repeat over many robots or
  # runs what the other cases run once (every robot's DAG elimination, chains of growing length,
  # generate's determinism across processes, the base parameters by SVD, the showcase headers'
  # freshness). The sanitizers make them no surer than the smaller runs of the same code do: under
  # them the 100-joint chain takes 77 s of CPU against 11 s, the others 68 s against 21 s.
  if(NOT EOMGEN_SANITIZE)
    add_test(NAME generator_long COMMAND generator_test --test-suite=long WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(generator_long PROPERTIES LABELS exhaustive)
  endif()
  # The regressor's 1,000-state proofs over every robot and URDF (the longest part under the
  # sanitizers), in their own process so that ctest -j runs them beside the rest.
  add_test(NAME generator_regressor COMMAND generator_test --test-suite=regressor WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(generator_regressor PROPERTIES LABELS exhaustive)
  # The long cases (a 40-joint chain: over ten minutes of CPU, more than the whole CI's budget), in
  # their own process with the label slow, registered with -DEOMGEN_SLOW_TESTS=ON (`ctest -L slow`).
  # The longest first, so that ctest -j on a fresh build (no timings of its own yet) does not
  # leave one core waiting on a long test started last: their seconds under the sanitizers.
  set_tests_properties(generator PROPERTIES COST 130)
  set_tests_properties(generator_robots_languages_report PROPERTIES COST 95)
  set_tests_properties(generator_cli_print_identify PROPERTIES COST 70)
  set_tests_properties(generator_hostile PROPERTIES COST 69)
  set_tests_properties(generator_mimic PROPERTIES COST 29)
  set_tests_properties(generator_regressor PROPERTIES COST 18)
  option(EOMGEN_SLOW_TESTS "register the slow generator tests (a 40-joint chain)" OFF)
  if(EOMGEN_SLOW_TESTS)
    add_test(NAME generator_slow COMMAND generator_test --test-suite=slow WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(generator_slow PROPERTIES LABELS slow)
  endif()
endif()

# The generated headers, proved against the runtime: the showcase headers kept in generated/ (kept
# what the generator makes now by generator_test), and one generated at build time by
# eomgen_generate() from every other robot of robots/, from each vendor arm of robots/urdf
# (cmake/robot_files.cmake) and from the models at the edges in tests/data. Each is compiled into
# the test with eomgen's warnings (-Werror).
if(EOMGEN_BUILD_GENERATOR)
  set(header_test_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_executable(generated_test)
  # The checks every header's test runs (support/header_check.hpp), compiled once rather than in
  # each header's file: loading the description and the runtime's algorithms are most of a small
  # header's compile time.
  add_library(eomgen_header_check OBJECT support/header_check.cpp support/controller_check.cpp support/bound_functions.cpp
              support/momentum_check.cpp support/mujoco_check.cpp support/contact_check.cpp)
  # They instantiate the runtime themselves (no eomgen_runtime_double): under clang++'s sanitizers
  # at -O1, calling the separately compiled algorithms made the derivative checks four times
  # slower (chain12's: 23 s against 5.8 s).
  target_link_libraries(eomgen_header_check PUBLIC eomgen_core doctest::doctest PRIVATE eomgen_warnings)
  target_include_directories(eomgen_header_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

  # add_header_test(NAME <name> ROBOT <description> [COMMITTED <header>] [AUTODIFF] [FLOATING_BASE]
  #                 [REGRESSOR] [MUJOCO] [CONTACT] [PARAM ...]): the proof of one header, the committed one or one
  # generated at build time with these options; MUJOCO (an MJCF robot) also against MuJoCo's own
  # dynamics of the file (support/mujoco_check.hpp); CONTACT its contact and impulse dynamics and
  # operational-space inertias (support/contact_check.hpp: the legged robots, the floating UR5 and
  # the two-armed torso). AUTODIFF also runs it with an autodiff scalar (in
  # the g++ build: it doubles a file's compile time, the UR5's 3.1 s to 6.8 s); the others are
  # proved in double and float (their derivatives against the runtime's autodiff rnea all the
  # same, support/controller_check.cpp).
  #
  # Under the sanitizers, the headers of eomgen_sanitized_headers only: one of each kind of code
  # the emitter writes (a chain of each joint type, a tree, floating bases, the regressor, Params,
  # coupled joints, a singular M), each header's paths being the same at every robot of its kind.
  # The g++ build proves every header's numbers; generating the others with the sanitized generator
  # and compiling them under the sanitizers cost about 90 s of CPU.
  set(eomgen_sanitized_headers planar_2r puma560 ur5 solo12 torso_two_arms cartesian_ppp ur5_floating planar_2r_param
      singular_planar_2r_m2_zero extreme_prismatic_chain4 trees_floating_branches urdf_panda_with_fingers
      vendor_gen3_robotiq_2f_85)
  function(add_header_test)
    cmake_parse_arguments(arg "AUTODIFF;FLOATING_BASE;REGRESSOR;MUJOCO;CONTACT;BATCH;PREPARED" "NAME;ROBOT;COMMITTED;PARAM;OUTPUT_DIR" "" ${ARGN})
    set(NAME ${arg_NAME})
    if(EOMGEN_SANITIZE AND NOT NAME IN_LIST eomgen_sanitized_headers)
      return()
    endif()
    set(ROBOT ${arg_ROBOT})
    set(FLOATING_BASE_OPTION false)
    set(REGRESSOR_CHECK 0)
    set(MUJOCO_CHECK 0)
    if(arg_MUJOCO)
      set(MUJOCO_CHECK 1)
    endif()
    set(CONTACT_CHECK 0)
    if(arg_CONTACT)
      set(CONTACT_CHECK 1)
    endif()
    set(BATCH_CHECK 0)
    if(arg_BATCH)
      set(BATCH_CHECK 1)
    endif()
    set(PREPARED_CHECK 0)
    if(arg_PREPARED)
      set(PREPARED_CHECK 1)
    endif()
    set(options)
    if(arg_FLOATING_BASE)
      set(FLOATING_BASE_OPTION true)
      list(APPEND options FLOATING_BASE)
    endif()
    if(arg_REGRESSOR)
      set(REGRESSOR_CHECK 1)
      list(APPEND options REGRESSOR)
    endif()
    if(arg_PARAM)
      list(APPEND options PARAM ${arg_PARAM})
    endif()
    if(arg_COMMITTED)
      if(NOT EXISTS ${arg_COMMITTED})
        message(FATAL_ERROR "${arg_COMMITTED} is missing: run the generator_test with EOMGEN_UPDATE_GOLDEN=1")
      endif()
      set(HEADER ${arg_COMMITTED})
    else()
      set(HEADER ${NAME}.hpp)
      eomgen_generate(TARGET generated_test ROBOT ${ROBOT} NAME ${NAME} ${options} OUTPUT_DIR ${header_test_dir}/${arg_OUTPUT_DIR})
    endif()
    configure_file(generated/header_test.cpp.in ${header_test_dir}/${NAME}_test.cpp @ONLY)
    target_sources(generated_test PRIVATE ${header_test_dir}/${NAME}_test.cpp)
    if(arg_AUTODIFF AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      set_source_files_properties(${header_test_dir}/${NAME}_test.cpp PROPERTIES COMPILE_DEFINITIONS EOMGEN_TEST_AUTODIFF)
    endif()
  endfunction()

  # The showcase headers of generated/, each as `eomgen generate` makes it (NAME:DESCRIPTION OPTIONS).
  set(showcase_names)
  foreach(entry ${EOMGEN_SHOWCASE_HEADERS})
    string(REGEX MATCH "^([a-z0-9_]+):([^ ]+)(.*)$" match "${entry}")
    set(name ${CMAKE_MATCH_1})
    set(robot ${CMAKE_MATCH_2})
    # Kept: each if(MATCHES) below sets CMAKE_MATCH_3 again.
    set(header_options "${CMAKE_MATCH_3}")
    set(flags)
    if(header_options MATCHES "--floating-base")
      list(APPEND flags FLOATING_BASE CONTACT)
    endif()
    if(header_options MATCHES "--regressor")
      list(APPEND flags REGRESSOR)
    endif()
    list(APPEND showcase_names ${name})
    add_header_test(NAME ${name} ROBOT ${PROJECT_SOURCE_DIR}/${robot} COMMITTED ${PROJECT_SOURCE_DIR}/generated/${name}.hpp
                    AUTODIFF BATCH ${flags})
  endforeach()
  # Every other robot of robots/, generated at build time (the two-armed torso, a tree, with its
  # regressor too). With an autodiff scalar like the showcase: a tree, a prismatic chain and the
  # floating UR5 (what the emitter writes differently for them); the others' code is of the same
  # kinds, proved in double and float.
  file(GLOB yaml_robots CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*.yaml)
  set(autodiff_robots torso_two_arms cartesian_ppp ur5_floating)
  set(cxx20_headers)
  foreach(robot ${yaml_robots})
    get_filename_component(name ${robot} NAME_WE)
    if(name IN_LIST showcase_names)
      continue()
    endif()
    set(flags)
    if(name STREQUAL "torso_two_arms")
      set(flags REGRESSOR CONTACT BATCH)
    endif()
    if(name STREQUAL "ur5_floating")
      set(flags CONTACT)
    endif()
    # Every inertial parameter in Params: each function given a Prepared against it given them.
    if(name STREQUAL "rx90")
      set(flags PREPARED)
    endif()
    if(name IN_LIST autodiff_robots)
      list(APPEND flags AUTODIFF)
      list(APPEND cxx20_headers ${header_test_dir}/robots/${name}.hpp)
    endif()
    add_header_test(NAME ${name} ROBOT ${robot} ${flags} OUTPUT_DIR robots)
  endforeach()
  foreach(name ${showcase_names})
    list(APPEND cxx20_headers ${PROJECT_SOURCE_DIR}/generated/${name}.hpp)
  endforeach()

  # Every vendor arm as a whole tree (panda_with_fingers: the arm and both fingers); and on a
  # floating base, the UR5 (the arm on a free base; Solo-12 is a showcase).
  set(urdf_dir ${EOMGEN_URDF_DIR})
  foreach(stem ${EOMGEN_VENDOR_ARMS})
    string(MAKE_C_IDENTIFIER "urdf_${stem}" name)
    set(flags)
    if(stem STREQUAL "panda_arm")
      set(flags BATCH)
    endif()
    add_header_test(NAME ${name} ROBOT ${urdf_dir}/${stem}.urdf REGRESSOR ${flags} OUTPUT_DIR urdf)
  endforeach()
  add_header_test(NAME urdf_ur5_floating ROBOT ${urdf_dir}/ur5.urdf FLOATING_BASE REGRESSOR OUTPUT_DIR urdf)
  # A vendor robot as it is shipped, inertias off physical included (tests/data/pinocchio, whose
  # five runtime models pinocchio_test.cpp proves against Pinocchio's values): ANYmal C on its
  # floating base, with its four cameras and hatch 50-100% off the triangle inequality. (The B1
  # and the PR2 headers prove the same code at 20 s more each under the sanitizers.)
  add_header_test(NAME vendor_anymal_c ROBOT ${CMAKE_CURRENT_SOURCE_DIR}/data/pinocchio/urdf/anymal_c.urdf FLOATING_BASE CONTACT
                  OUTPUT_DIR vendor)
  # A Kinova Gen3 with a Robotiq 2F-85: the gripper's six joints tied to one by five mimic joints.
  add_header_test(NAME vendor_gen3_robotiq_2f_85 ROBOT ${urdf_dir}/gen3_robotiq_2f_85.urdf OUTPUT_DIR vendor)
  # Run-time parameters (--param): the UR5 with its payload and gravity in Params, proved at the
  # defaults like the others and at random payloads against the URDF with the payload written in
  # as a fixed link (generated/payload_test.cpp); the notes' 2R with one of its parameters kept
  # and the others folded, and a payload.
  add_header_test(NAME urdf_ur5_payload ROBOT ${urdf_dir}/ur5.urdf PARAM payload.mass,payload.com,payload.inertia,gravity
                  PREPARED OUTPUT_DIR urdf)
  target_sources(generated_test PRIVATE generated/support_test.cpp generated/linear_algebra_test.cpp)
  if(NOT EOMGEN_SANITIZE)  # their headers are not among eomgen_sanitized_headers
    target_sources(generated_test PRIVATE generated/payload_test.cpp generated/functions_test.cpp)
  endif()
  # MuJoCo Menagerie's models of robots/mjcf: a 7-DOF and a 6-DOF arm, the Panda with its coupled
  # fingers, a quadruped and a humanoid on their free joints, each header also against MuJoCo's
  # dynamics of its file. In the g++ build without the sanitizers only: the five headers take
  # about a minute and a half to compile (the humanoid's is 1.6 MB), and the sanitized build
  # proves the same reader and emitter on the URDF robots; generator_test compares the runtime
  # model of each file with MuJoCo in every build.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT EOMGEN_SANITIZE)
    foreach(stem panda_nohand ur5e panda go2 h1)
      set(flags MUJOCO)
      if(stem STREQUAL "go2" OR stem STREQUAL "h1")
        list(APPEND flags CONTACT)
      endif()
      add_header_test(NAME mjcf_${stem} ROBOT ${PROJECT_SOURCE_DIR}/robots/mjcf/${stem}.xml ${flags} OUTPUT_DIR mjcf)
    endforeach()
  endif()
  # --functions: three functions of the UR5 alone (generated/functions_test.cpp).
  if(NOT EOMGEN_SANITIZE)
    eomgen_generate(TARGET generated_test ROBOT ${PROJECT_SOURCE_DIR}/robots/ur5.yaml NAME ur5_functions
                    FUNCTIONS mass_matrix,inverse_dynamics,tip_pose OUTPUT_DIR ${header_test_dir}/robots)
  endif()
  # --param base.* and payload@FRAME.*: Solo-12's trunk and a payload at a foot in Params
  # (generated/base_payload_test.cpp), proved there at the defaults and at random values.
  if(NOT EOMGEN_SANITIZE)
    eomgen_generate(TARGET generated_test ROBOT ${urdf_dir}/solo12.urdf NAME urdf_solo12_params FLOATING_BASE
                    PARAM base.mass,base.com,base.inertia,payload@HR_FOOT.mass,payload@HR_FOOT.com,payload@HR_FOOT.inertia
                    OUTPUT_DIR ${header_test_dir}/urdf)
    target_sources(generated_test PRIVATE generated/base_payload_test.cpp)
  endif()
  # The headers' support code on its own: its vectorized sines, cosines and rows exist where the
  # compiler targets AVX2 (AVX): this machine's instruction set, optimized as a user's build would be.
  set_source_files_properties(generated/support_test.cpp PROPERTIES COMPILE_OPTIONS "-march=native;-O2")
  target_compile_definitions(generated_test PRIVATE EOMGEN_URDF_DIR="${urdf_dir}" EOMGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_header_test(NAME planar_2r_param ROBOT ${PROJECT_SOURCE_DIR}/robots/planar_2r.yaml PARAM m1,payload.mass BATCH PREPARED OUTPUT_DIR robots)
  # Parameters and coordinates named like the structured form's own symbols, kept in Params.
  add_header_test(NAME planar_2r_dag_names ROBOT ${CMAKE_CURRENT_SOURCE_DIR}/data/names/planar_2r_dag_names.yaml
                  PARAM c1,s2,t0,t3,t5 OUTPUT_DIR names)
  # The showcase YAML robots with the regressor too: the PUMA 560 (friction and armature, standard
  # DH), the notes' planar 2R (symbolic).
  foreach(stem puma560 planar_2r)
    add_header_test(NAME regressor_${stem} ROBOT ${PROJECT_SOURCE_DIR}/robots/${stem}.yaml REGRESSOR OUTPUT_DIR robots)
  endforeach()
  # Models at the edges, each header generated at build time and proved the same way: data/singular
  # (M singular: massless distal links; the header holds what is defined, and the proof compares
  # that) and data/extreme (a chain of prismatic joints only) and data/trees (a floating base with two branches) and data/planar (a mobile base on a URDF planar joint).
  foreach(kind singular extreme trees planar)
    file(GLOB edge_robots CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/${kind}/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/${kind}/*.urdf)
    foreach(robot ${edge_robots})
      get_filename_component(stem ${robot} NAME_WE)
      string(MAKE_C_IDENTIFIER "${kind}_${stem}" name)
      add_header_test(NAME ${name} ROBOT ${robot} OUTPUT_DIR ${kind})
    endforeach()
  endforeach()
  target_link_libraries(generated_test PRIVATE eomgen_test_main eomgen_header_check eomgen_core eomgen_warnings)
  # The headers' tests without optimization: they prove the code right, the benchmarks time it, and
  # the optimizer takes most of a large header's compile time (chain12's derivatives: 48 s at -O2,
  # 5 s at -O0 with g++). The checks they call (eomgen_header_check) keep the build's level.
  target_compile_options(generated_test PRIVATE -O0)
  if(EOMGEN_PCH)
    target_precompile_headers(generated_test PRIVATE <doctest/doctest.h> <Eigen/Core> <cmath> <functional> <utility> <vector>
                              <unsupported/Eigen/AutoDiff> <support/header_check.hpp> <support/controller_check.hpp>
                              <support/bound_functions.hpp> <support/momentum_check.hpp>)
    set_source_files_properties(generated/support_test.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)  # its own flags
  endif()
  target_include_directories(generated_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME generated COMMAND generated_test)
endif()

# The headers compile clean as C++20, every function instantiated: the showcase's and the ones
# proved with an autodiff scalar (a chain, a tree, a prismatic chain, floating bases). Compiled,
# never run, one file each so that they build side by side: in the build without the sanitizers
# only.
if(EOMGEN_BUILD_GENERATOR AND NOT EOMGEN_SANITIZE)
  set(cxx20_sources)
  foreach(header ${cxx20_headers})
    get_filename_component(NAME ${header} NAME_WE)
    set(source "// Generated by tests/CMakeLists.txt: ${NAME}.hpp with every function instantiated, as C++20.\n")
    string(APPEND source "#include \"generated/instantiate.hpp\"\n#include \"${header}\"\nEOMGEN_INSTANTIATE_HEADER(${NAME})\n")
    file(CONFIGURE OUTPUT ${header_test_dir}/cxx20_${NAME}.cpp CONTENT "${source}")
    list(APPEND cxx20_sources ${header_test_dir}/cxx20_${NAME}.cpp)
  endforeach()
  # The headers generated at build time are generated_test's; listed here so that they are made first.
  add_library(generated_cxx20 OBJECT ${cxx20_sources} ${cxx20_headers})
  target_include_directories(generated_cxx20 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(generated_cxx20 PRIVATE Eigen3::Eigen eomgen_warnings)
  set_target_properties(generated_cxx20 PROPERTIES CXX_STANDARD 20)
  # Compiled only (every function, double and float), never run: no optimization needed.
  target_compile_options(generated_cxx20 PRIVATE -O0)
endif()
