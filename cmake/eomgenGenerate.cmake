# eomgen_generate(TARGET <target> ROBOT <description> [NAME <name>] [TIP <link>[,<link>...]] [FLOATING_BASE] [REGRESSOR]
#                 [PARAM <name>[,<name>...]] [OUTPUT_DIR <dir>])
#
# Generates <name>.hpp from a robot description (.yaml or .urdf) at build time and adds it to
# <target>, with its directory on the target's include path. The header is regenerated when the
# description or the eomgen executable changes. NAME defaults to the description's file name
# without extension; OUTPUT_DIR to ${CMAKE_CURRENT_BINARY_DIR}/eomgen. The generated header's
# banner names the description by its path relative to ${CMAKE_CURRENT_SOURCE_DIR}. TIP and
# FLOATING_BASE are eomgen's --tip and --floating-base (URDF only); REGRESSOR is --regressor; PARAM
# is --param, the quantities kept in the header's Params (payload.mass,payload.com, gravity, ...).
function(eomgen_generate)
  cmake_parse_arguments(arg "FLOATING_BASE;REGRESSOR" "TARGET;ROBOT;NAME;TIP;PARAM;OUTPUT_DIR" "" ${ARGN})
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "eomgen_generate: unknown arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  foreach(required TARGET ROBOT)
    if(NOT arg_${required})
      message(FATAL_ERROR "eomgen_generate: ${required} is required")
    endif()
  endforeach()
  if(NOT TARGET ${arg_TARGET})
    message(FATAL_ERROR "eomgen_generate: ${arg_TARGET} is not a target")
  endif()
  if(NOT TARGET eomgen::eomgen)
    message(FATAL_ERROR "eomgen_generate: the eomgen executable (eomgen::eomgen) is not available")
  endif()
  get_filename_component(robot "${arg_ROBOT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${robot}")
    message(FATAL_ERROR "eomgen_generate: ${arg_ROBOT}: no such file")
  endif()
  if(NOT arg_NAME)
    get_filename_component(arg_NAME "${robot}" NAME_WE)
  endif()
  if(NOT arg_OUTPUT_DIR)
    set(arg_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/eomgen")
  endif()
  file(RELATIVE_PATH shown "${CMAKE_CURRENT_SOURCE_DIR}" "${robot}")
  set(load_args)
  if(arg_TIP)
    set(load_args --tip ${arg_TIP})
  endif()
  if(arg_FLOATING_BASE)
    list(APPEND load_args --floating-base)
  endif()
  if(arg_REGRESSOR)
    list(APPEND load_args --regressor)
  endif()
  if(arg_PARAM)
    list(APPEND load_args --param ${arg_PARAM})
  endif()
  set(header "${arg_OUTPUT_DIR}/${arg_NAME}.hpp")
  add_custom_command(OUTPUT "${header}"
    COMMAND eomgen::eomgen generate "${shown}" -o "${arg_OUTPUT_DIR}" --name ${arg_NAME} ${load_args}
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
    DEPENDS "${robot}" eomgen::eomgen "$<TARGET_FILE:eomgen::eomgen>"
    COMMENT "eomgen: generating ${arg_NAME}.hpp from ${shown}"
    VERBATIM)
  target_sources(${arg_TARGET} PRIVATE "${header}")
  target_include_directories(${arg_TARGET} PRIVATE "${arg_OUTPUT_DIR}")
endfunction()
