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
  # Standing balance of Solo-12 under a push, simulated with its header's contact dynamics.
  add_executable(solo12_balance solo12_balance.cpp)
  target_link_libraries(solo12_balance PRIVATE Eigen3::Eigen eomgen_warnings)
  eomgen_generate(TARGET solo12_balance ROBOT ../robots/urdf/solo12.urdf NAME solo12 FLOATING_BASE
                  FUNCTIONS contact_forward_dynamics,total_mass,nonlinear_effects,center_of_mass,center_of_mass_jacobian,centroidal_momentum_matrix,tip_pose)
  if(EOMGEN_BUILD_TESTS)
    add_test(NAME solo12_balance COMMAND solo12_balance)
  endif()
endif()
