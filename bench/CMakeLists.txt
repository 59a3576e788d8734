find_package(benchmark REQUIRED)
add_executable(runtime_bench runtime_bench.cpp)
target_link_libraries(runtime_bench PRIVATE eomgen::runtime benchmark::benchmark eomgen_warnings)
target_include_directories(runtime_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# g++ 12 warns inside its own AVX-512 intrinsics at -march=native (a known false positive).
target_compile_options(runtime_bench PRIVATE -march=native $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

# The emitted headers against the runtime, in one binary: the UR5 and the PUMA 560 of generated/,
# the others generated at build time. The UR5 needs only the runtime; the rest need eomgen_core.
add_executable(emitted_bench emitted_bench.cpp)
target_link_libraries(emitted_bench PRIVATE eomgen::runtime benchmark::benchmark eomgen_warnings)
target_include_directories(emitted_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR})
target_compile_options(emitted_bench PRIVATE -march=native $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
if(TARGET eomgen::core)
  target_link_libraries(emitted_bench PRIVATE eomgen::core)
  target_compile_definitions(emitted_bench PRIVATE EOMGEN_BENCH_HAVE_CORE EOMGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   EOMGEN_URDF_DIR="${EOMGEN_URDF_DIR}")
  # Generated at build time: the Panda, a 12-joint chain, a quadruped on a floating base, an arm with two fingers.
  eomgen_generate(TARGET emitted_bench ROBOT ${PROJECT_SOURCE_DIR}/robots/panda.yaml)
  eomgen_generate(TARGET emitted_bench ROBOT ${PROJECT_SOURCE_DIR}/robots/chain12.yaml)
  eomgen_generate(TARGET emitted_bench ROBOT ${PROJECT_SOURCE_DIR}/robots/urdf/solo12.urdf NAME solo12 FLOATING_BASE)
  eomgen_generate(TARGET emitted_bench ROBOT ${EOMGEN_URDF_DIR}/panda_with_fingers.urdf NAME panda_tree)
endif()

# eomgen generate's time, memory and op counts over robots/ and synthetic chains.
if(TARGET eomgen::core)
  add_executable(generation_bench generation_bench.cpp)
  target_link_libraries(generation_bench PRIVATE eomgen::core eomgen_warnings)
  target_compile_definitions(generation_bench PRIVATE EOMGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The emitted regressor against the runtime's, in one binary: UR5, Panda and iiwa14 from the
# URDFs of robots/urdf, their headers generated with --regressor at build time.
if(TARGET eomgen::core)
  add_executable(regressor_bench regressor_bench.cpp)
  target_link_libraries(regressor_bench PRIVATE eomgen::core eomgen::runtime benchmark::benchmark eomgen_warnings)
  target_compile_definitions(regressor_bench PRIVATE EOMGEN_URDF_DIR="${EOMGEN_URDF_DIR}")
  target_compile_options(regressor_bench PRIVATE -march=native $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  foreach(robot ur5 panda_arm iiwa14)
    eomgen_generate(TARGET regressor_bench ROBOT ${EOMGEN_URDF_DIR}/${robot}.urdf
                    NAME regressor_${robot} REGRESSOR)
  endforeach()
endif()

# What a controller calls besides inverse dynamics (derivatives, {M, h}, tip kinematics) against
# the runtime, in one binary: UR5, Panda and iiwa14 from robots/urdf, generated at build time.
if(TARGET eomgen::core)
  add_executable(controller_bench controller_bench.cpp)
  target_link_libraries(controller_bench PRIVATE eomgen::core eomgen::runtime benchmark::benchmark eomgen_warnings)
  target_compile_definitions(controller_bench PRIVATE EOMGEN_URDF_DIR="${EOMGEN_URDF_DIR}")
  # g++ 12's false positive in its AVX-512 intrinsics is also -Wuninitialized here.
  target_compile_options(controller_bench PRIVATE -march=native $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>
                                                  $<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized>)
  foreach(robot ur5 panda_arm iiwa14)
    eomgen_generate(TARGET controller_bench ROBOT ${EOMGEN_URDF_DIR}/${robot}.urdf
                    NAME controller_${robot})
  endforeach()
endif()

# What a legged robot's whole-body controller calls (centre of mass and its Jacobian, A_G and its
# bias, a foot's contact Jacobian and its bias) against the runtime, in one binary: Solo-12 and
# Go2 on their floating bases, generated at build time.
if(TARGET eomgen::core)
  add_executable(centroidal_bench centroidal_bench.cpp)
  target_link_libraries(centroidal_bench PRIVATE eomgen::core eomgen::runtime benchmark::benchmark eomgen_warnings)
  # Without -march=native: the runtime's Model is made by eomgen_core, which is built without it,
  # and freed here; with AVX, Eigen would free its vectors with its own aligned allocator, not
  # the malloc that made them.
  target_compile_definitions(centroidal_bench PRIVATE EOMGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  eomgen_generate(TARGET centroidal_bench ROBOT ${PROJECT_SOURCE_DIR}/robots/urdf/solo12.urdf NAME centroidal_solo12 FLOATING_BASE
                  FUNCTIONS center_of_mass,center_of_mass_jacobian,centroidal_momentum_matrix,centroidal_momentum_bias,contact_jacobian,contact_jacobian_dot_times_qd,contact_forward_dynamics,friction_torque QUIET)
  eomgen_generate(TARGET centroidal_bench ROBOT ${PROJECT_SOURCE_DIR}/robots/mjcf/go2.xml NAME centroidal_go2
                  FUNCTIONS center_of_mass,center_of_mass_jacobian,centroidal_momentum_matrix,centroidal_momentum_bias,contact_jacobian,contact_jacobian_dot_times_qd,contact_forward_dynamics,friction_torque QUIET)
endif()

# A legged robot's functions from its header alone, built as a controller would be (-march=native).
if(TARGET eomgen::eomgen)
  add_executable(legged_bench legged_bench.cpp)
  target_link_libraries(legged_bench PRIVATE Eigen3::Eigen benchmark::benchmark eomgen_warnings)
  target_compile_options(legged_bench PRIVATE -march=native $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  eomgen_generate(TARGET legged_bench ROBOT ${PROJECT_SOURCE_DIR}/robots/urdf/solo12.urdf NAME legged_solo12 FLOATING_BASE
                  FUNCTIONS center_of_mass,center_of_mass_jacobian,centroidal_momentum_matrix,centroidal_momentum_bias,contact_forward_dynamics QUIET)
endif()

# eomgen identify's wall time and peak memory on a log of a million samples of a 7-joint arm.
if(TARGET eomgen::core)
  add_executable(identify_bench identify_bench.cpp)
  target_link_libraries(identify_bench PRIVATE eomgen::core eomgen::runtime eomgen_warnings)
  target_compile_definitions(identify_bench PRIVATE EOMGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EOMGEN_CLI="$<TARGET_FILE:eomgen>")
  add_dependencies(identify_bench eomgen)
endif()

# The batch forms (NAME_batch, a state to each SIMD lane) against a loop over the states, from the
# header alone, built as a controller would be (-march=native): UR5, Panda, Solo-12.
if(TARGET eomgen::eomgen)
  # Run-time parameters: the RX-90 with its 60 inertial parameters in Params, given them or a
  # Prepared, against the same arm with them as numbers, and its dynamics over the base parameters.
  add_executable(prepared_bench prepared_bench.cpp)
  target_link_libraries(prepared_bench PRIVATE Eigen3::Eigen benchmark::benchmark eomgen_warnings)
  target_compile_options(prepared_bench PRIVATE -march=native $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  eomgen_generate(TARGET prepared_bench ROBOT ${PROJECT_SOURCE_DIR}/robots/rx90.yaml NAME rx90_params
                  FUNCTIONS inverse_dynamics REGRESSOR QUIET)
  eomgen_generate(TARGET prepared_bench ROBOT ${PROJECT_SOURCE_DIR}/robots/rx90.yaml NAME rx90_numbers
                  FUNCTIONS inverse_dynamics PARAM gravity QUIET)

  add_executable(batch_bench batch_bench.cpp)
  target_link_libraries(batch_bench PRIVATE Eigen3::Eigen benchmark::benchmark eomgen_warnings)
  target_compile_options(batch_bench PRIVATE -march=native $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  set(batch_functions inverse_dynamics,mass_matrix,forward_dynamics,inverse_dynamics_derivatives,forward_dynamics_derivatives)
  eomgen_generate(TARGET batch_bench ROBOT ${EOMGEN_URDF_DIR}/ur5.urdf NAME batch_ur5 FUNCTIONS ${batch_functions} QUIET)
  eomgen_generate(TARGET batch_bench ROBOT ${EOMGEN_URDF_DIR}/panda_arm.urdf NAME batch_panda FUNCTIONS ${batch_functions} QUIET)
  eomgen_generate(TARGET batch_bench ROBOT ${PROJECT_SOURCE_DIR}/robots/urdf/solo12.urdf NAME batch_solo12 FLOATING_BASE
                  FUNCTIONS ${batch_functions} QUIET)
endif()
