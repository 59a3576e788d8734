cmake_minimum_required(VERSION 3.20)
project(eomgen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Options default on only when eomgen is the top-level project.
set(eomgen_top_level OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(eomgen_top_level ON)
endif()
option(EOMGEN_BUILD_TESTS "Build the test suites" ${eomgen_top_level})
option(EOMGEN_BUILD_EXAMPLES "Build the examples" ${eomgen_top_level})
option(EOMGEN_BUILD_GENERATOR "Build the generator (needs GiNaC, yaml-cpp, urdfdom, CLI11, fmt)" ${eomgen_top_level})
option(EOMGEN_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" OFF)
option(EOMGEN_WERROR "Treat warnings as errors" ${eomgen_top_level})
option(EOMGEN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Precompiled headers of the largest targets (the standard library, GiNaC, Eigen, fmt, doctest),
# which scripts/test.sh turns on: clang++ compiles generator_test a quarter faster. Off by
# default, so that a developer's build still finds a file that does not include what it uses.
option(EOMGEN_PCH "Precompile the common headers of eomgen_core and the test suites" OFF)
# Unity batches (CMake's UNITY_BUILD, eight sources to a unit) of eomgen_core,
# which scripts/test.sh turns on: their sources instantiate the same templates (Eigen, GiNaC, fmt,
# the runtime's algorithms), and a batch does it once (g++: eomgen_core in 277 s of CPU instead of
# 356). Off by default, so that a developer's change recompiles one file, and a file that leans on
# another's includes or names is still found.
option(EOMGEN_UNITY "Compile eomgen_core in unity batches" OFF)
option(EOMGEN_FUZZ "Build the libFuzzer targets of fuzz/ (clang++; sanitized like EOMGEN_SANITIZE)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Warnings for eomgen's own targets (not pushed onto consumers of eomgen::runtime).
add_library(eomgen_warnings INTERFACE)
target_compile_options(eomgen_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${EOMGEN_WERROR}>:-Werror>)

# The numeric reference: header-only, Eigen only.
add_library(eomgen_runtime INTERFACE)
add_library(eomgen::runtime ALIAS eomgen_runtime)
target_include_directories(eomgen_runtime INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(eomgen_runtime INTERFACE Eigen3::Eigen)
target_compile_features(eomgen_runtime INTERFACE cxx_std_17)
set_target_properties(eomgen_runtime PROPERTIES EXPORT_NAME runtime)

if(EOMGEN_SANITIZE OR EOMGEN_FUZZ)
  include(cmake/sanitizers/sanitize.cmake)  # for every target from here on
endif()
if(EOMGEN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "EOMGEN_FUZZ needs clang++ (libFuzzer)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for the fuzzer in every target
endif()
# The runtime's algorithms at double compiled once (runtime/src/double.cpp) for eomgen's own
# programs, whose files include the runtime by the dozen: each then declares them only
# (EOMGEN_EXTERN_DOUBLE, eomgen/runtime.hpp). Not installed; users include the runtime as is.
add_library(eomgen_runtime_double STATIC runtime/src/double.cpp)
target_link_libraries(eomgen_runtime_double PUBLIC eomgen_runtime PRIVATE eomgen_warnings)
target_compile_definitions(eomgen_runtime_double PUBLIC EOMGEN_EXTERN_DOUBLE)
include(cmake/eomgenGenerate.cmake)  # eomgen_generate(), also installed with the package
include(cmake/robot_files.cmake)  # the URDFs of robots/urdf that tests and benchmarks use
if(EOMGEN_BUILD_GENERATOR)
  add_subdirectory(generator)
endif()
if(EOMGEN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(EOMGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EOMGEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(EOMGEN_FUZZ)
  add_subdirectory(fuzz)
endif()

include(GNUInstallDirs)
install(DIRECTORY runtime/include/eomgen DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS eomgen_runtime EXPORT eomgenTargets)
install(EXPORT eomgenTargets NAMESPACE eomgen:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eomgen)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/eomgenConfig.cmake.in
  ${PROJECT_BINARY_DIR}/eomgenConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eomgen)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/eomgenConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/eomgenConfig.cmake ${PROJECT_BINARY_DIR}/eomgenConfigVersion.cmake
              cmake/eomgenGenerate.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eomgen)
