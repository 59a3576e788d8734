# Installs eomgen from BUILD_DIR into a fresh prefix, then configures, builds and runs the consumer
# project against it with find_package(eomgen). When BUILD_DIR has the generator, the eomgen
# executable must be in the prefix's bin/ and the consumer generates planar_2r.hpp with it.
set(work ${BUILD_DIR}/consumer-test)
file(REMOVE_RECURSE ${work})
file(STRINGS ${BUILD_DIR}/CMakeCache.txt generator REGEX "^EOMGEN_BUILD_GENERATOR:BOOL=")
string(REGEX REPLACE "^[^=]*=" "" generator "${generator}")
set(consumer_args)
if(generator)
  set(consumer_args "-DPLANAR_2R=${SOURCE_DIR}/robots/planar_2r.yaml")
endif()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer test: '${ARGN}' failed (${rc})")
  endif()
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${work}/prefix)
if(consumer_args AND NOT EXISTS ${work}/prefix/bin/eomgen)
  message(FATAL_ERROR "consumer test: the eomgen executable was not installed into ${work}/prefix/bin")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${work}/build -G Ninja
    -DCMAKE_PREFIX_PATH=${work}/prefix -DCMAKE_CXX_COMPILER=${CXX} ${consumer_args})
run(${CMAKE_COMMAND} --build ${work}/build)
run(${work}/build/consumer)
