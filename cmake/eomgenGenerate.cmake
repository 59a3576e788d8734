# eomgen_generate(TARGET <target> ROBOT <description> [OUTPUT_DIR <dir>] [OPTION [<value>]]...)
#
# Generates a robot's header from its description (.yaml or .urdf) at build time and adds it to
# <target>, with its directory on the target's include path. The header is regenerated when the
# description or the eomgen executable changes. OUTPUT_DIR is `eomgen generate -o` (default
# ${CMAKE_CURRENT_BINARY_DIR}/eomgen); every other option is one of `eomgen generate`'s, its
# keyword the option's name in capitals with '_' for '-':
#
#   NAME <name>            --name: the namespace and file name (default: the description's file name)
#   LANG cpp|c|python|matlab   --lang: NAME.hpp (default), NAME.h, NAME.py or NAME.m
#   FUNCTIONS <f>[,<f>...] --functions: only these functions of the header
#   TIP <link>[,<link>...] --tip (URDF, SDF)      PARAM <name>[,<name>...]  --param
#   MODEL <name>           --model (SDF world)    FLOATING_BASE             --floating-base (URDF, SDF)
#                                                 PLANAR_BASE               --planar-base (URDF, SDF, MJCF)
#   SNAP_ANGLES <tol>      --snap-angles
#   REGRESSOR              --regressor            STRICT                    --strict
#   REPAIR_INERTIA         --repair-inertia       STATS, QUIET              --stats, --quiet
#   MIMIC coupled|independent  --mimic: mimic joints tied to their source (default) or joints of their own
#   XACRO_ARG <name>:=<value>...   --xacro-arg, once for each (xacro)
#   PACKAGE_PATH <pkg>=<dir>...    --package-path, once for each: $(find pkg) in a xacro file
#   XACRO builtin|<program>        --xacro: eomgen's expander, or the xacro program to run
#
# A xacro description's header is regenerated when the top file changes; the files it includes
# are not dependencies of the build (list them in the target's sources to make them so).
#
# So a hint that eomgen prints into a build log (`--snap-angles 1e-4`) is acted on as
# SNAP_ANGLES 1e-4. The banner names the description by its path relative to
# ${CMAKE_CURRENT_SOURCE_DIR}. A test of eomgen holds these lists equal to the command line's.
set(EOMGEN_GENERATE_FLAGS FLOATING_BASE PLANAR_BASE REGRESSOR STRICT REPAIR_INERTIA STATS QUIET)
set(EOMGEN_GENERATE_VALUES NAME LANG FUNCTIONS TIP MODEL PARAM SNAP_ANGLES MIMIC XACRO_ARG PACKAGE_PATH XACRO)
set(EOMGEN_GENERATE_REPEATED XACRO_ARG PACKAGE_PATH)  # values that take a list, one option each

function(eomgen_generate)
  set(single ${EOMGEN_GENERATE_VALUES})
  list(REMOVE_ITEM single ${EOMGEN_GENERATE_REPEATED})
  cmake_parse_arguments(arg "${EOMGEN_GENERATE_FLAGS}" "TARGET;ROBOT;OUTPUT_DIR;${single}" "${EOMGEN_GENERATE_REPEATED}" ${ARGN})
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "eomgen_generate: unknown arguments: ${arg_UNPARSED_ARGUMENTS} (options: "
                        "${EOMGEN_GENERATE_VALUES} with a value, ${EOMGEN_GENERATE_FLAGS} without)")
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
  set(extension .hpp)
  if(arg_LANG)
    set(extensions cpp .hpp c .h python .py matlab .m)
    list(FIND extensions "${arg_LANG}" at)
    if(at LESS 0 OR NOT at MATCHES "^[02468]$")
      message(FATAL_ERROR "eomgen_generate: LANG ${arg_LANG}: expected cpp, c, python or matlab")
    endif()
    math(EXPR at "${at} + 1")
    list(GET extensions ${at} extension)
  endif()
  file(RELATIVE_PATH shown "${CMAKE_CURRENT_SOURCE_DIR}" "${robot}")
  set(options)
  foreach(keyword ${EOMGEN_GENERATE_VALUES})
    if(NOT keyword STREQUAL "NAME" AND DEFINED arg_${keyword})
      string(TOLOWER "--${keyword}" option)
      string(REPLACE "_" "-" option "${option}")
      foreach(value ${arg_${keyword}})
        list(APPEND options ${option} ${value})
      endforeach()
    endif()
  endforeach()
  foreach(keyword ${EOMGEN_GENERATE_FLAGS})
    if(arg_${keyword})
      string(TOLOWER "--${keyword}" option)
      string(REPLACE "_" "-" option "${option}")
      list(APPEND options ${option})
    endif()
  endforeach()
  set(header "${arg_OUTPUT_DIR}/${arg_NAME}${extension}")
  add_custom_command(OUTPUT "${header}"
    COMMAND eomgen::eomgen generate "${shown}" -o "${arg_OUTPUT_DIR}" --name ${arg_NAME} ${options}
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
    DEPENDS "${robot}" eomgen::eomgen "$<TARGET_FILE:eomgen::eomgen>"
    COMMENT "eomgen: generating ${arg_NAME}${extension} from ${shown}"
    VERBATIM)
  target_sources(${arg_TARGET} PRIVATE "${header}")
  target_include_directories(${arg_TARGET} PRIVATE "${arg_OUTPUT_DIR}")
endfunction()
