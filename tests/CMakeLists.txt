find_package(doctest REQUIRED)

add_library(eomgen_test_main OBJECT test_main.cpp)
target_link_libraries(eomgen_test_main PUBLIC doctest::doctest)

# The runtime's suites: the notes' examples, cross-checks between algorithms, properties, and the
# Modern Robotics facade against the textbook library's documented values.
add_executable(runtime_test spatial_test.cpp dynamics_test.cpp modern_robotics_test.cpp autodiff_test.cpp)
target_link_libraries(runtime_test PRIVATE eomgen_test_main eomgen::runtime eomgen_warnings)
target_include_directories(runtime_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME runtime COMMAND runtime_test)

# Its own binary: it replaces the global operator new to count allocations.
add_executable(allocation_test allocation_test.cpp)
target_link_libraries(allocation_test PRIVATE eomgen_test_main eomgen::runtime eomgen_warnings)
target_include_directories(allocation_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME allocation COMMAND allocation_test)

# The installed package works from a separate project (find_package(eomgen), eomgen::runtime).
add_test(NAME installed_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)

# The generator's suites: descriptions (YAML, URDF), the Model, and the command line.
if(EOMGEN_BUILD_GENERATOR)
  file(GLOB generator_tests CONFIGURE_DEPENDS generator/*_test.cpp)
  add_executable(generator_test ${generator_tests})
  target_link_libraries(generator_test PRIVATE eomgen_test_main eomgen_core eomgen_warnings)
  target_include_directories(generator_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(generator_test PRIVATE EOMGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             EOMGEN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared" EOMGEN_CLI="$<TARGET_FILE:eomgen>")
  add_dependencies(generator_test eomgen)
  add_test(NAME generator COMMAND generator_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
