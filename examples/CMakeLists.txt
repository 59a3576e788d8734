if(EOMGEN_BUILD_TESTS)
  enable_testing()  # examples/ is added before the top level's enable_testing()
endif()

add_executable(planar_2r_demo planar_2r_demo.cpp)
target_link_libraries(planar_2r_demo PRIVATE eomgen::runtime eomgen_warnings)

# Computed-torque control of the UR5 on its header, generated at build time (needs the generator).
if(TARGET eomgen::eomgen)
  add_executable(computed_torque_ur5 computed_torque_ur5.cpp)
  target_link_libraries(computed_torque_ur5 PRIVATE Eigen3::Eigen eomgen_warnings)
  eomgen_generate(TARGET computed_torque_ur5 ROBOT ../robots/ur5.yaml NAME ur5)
  if(EOMGEN_BUILD_TESTS)
    add_test(NAME computed_torque_ur5 COMMAND computed_torque_ur5)
  endif()
endif()
