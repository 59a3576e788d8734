# The generator: a library (eomgen_core) and a thin CLI (eomgen).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)  # urdfdom's headers include it
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(sdformat12 REQUIRED)  # Gazebo's SDF parser (libsdformat-dev)
find_package(mujoco REQUIRED)  # MJCF: MuJoCo's own compiler reads it (description/mujoco_compile.hpp)
# Debian's libmujoco-dev 2.2.2 names a folder of qhull's headers it does not ship among the
# target's include folders, which CMake refuses; MuJoCo's own headers do not include them.
get_target_property(mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
if(mujoco_includes)
  list(FILTER mujoco_includes EXCLUDE REGEX "qhull")
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${mujoco_includes}")
endif()
set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_GLOBAL TRUE)  # the tests and the fuzz targets link it too

file(GLOB core_sources CONFIGURE_DEPENDS model/*.cpp description/*.cpp symbolic/*.cpp ir/*.cpp emit/*.cpp emit/*/*.cpp identify/*.cpp)
add_library(eomgen_core STATIC ${core_sources})
if(EOMGEN_UNITY)
  set_target_properties(eomgen_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endif()
add_library(eomgen::core ALIAS eomgen_core)
target_include_directories(eomgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The output languages: every folder of emit/ with a backend.cpp, listed for emit/backend.cpp as
# EOMGEN_BACKEND(folder) lines, so that a new language is a new folder (emit/backend.hpp).
file(GLOB backend_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/emit/*/backend.cpp)
set(backend_list "")
foreach(source IN LISTS backend_sources)
  get_filename_component(folder ${source} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  string(APPEND backend_list "EOMGEN_BACKEND(${folder})\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/backends.inc CONTENT "${backend_list}")
target_include_directories(eomgen_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
if(EOMGEN_PCH)
  target_precompile_headers(eomgen_core PRIVATE <algorithm> <functional> <map> <optional> <set> <sstream> <string> <vector>
                            <fmt/format.h> <ginac/ginac.h> <Eigen/Dense> <model/model.hpp> <error.hpp>)
endif()
target_compile_definitions(eomgen_core PRIVATE EOMGEN_VERSION="${PROJECT_VERSION}")
target_link_libraries(eomgen_core PUBLIC eomgen::runtime PkgConfig::GINAC
                      PRIVATE eomgen_runtime_double PkgConfig::URDFDOM PkgConfig::TINYXML PkgConfig::TINYXML2 sdformat12::sdformat12 mujoco::mujoco yaml-cpp fmt::fmt eomgen_warnings)

# The templates of templates/ compiled into eomgen_core at build time (emit/template.hpp), so an
# installed eomgen needs no templates/; editing or adding one regenerates the source.
file(GLOB_RECURSE template_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*)
list(FILTER template_files EXCLUDE REGEX "/templates/(.*/)?\\.|~$")  # hidden files, editors' backups
set(embedded_templates_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp)
add_custom_command(OUTPUT ${embedded_templates_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded_templates_cpp} -DTEMPLATE_DIR=${PROJECT_SOURCE_DIR}/templates
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_templates.cmake -- ${template_files}
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_templates.cmake ${template_files}
  COMMENT "Embedding templates/ into eomgen_core"
  VERBATIM)
target_sources(eomgen_core PRIVATE ${embedded_templates_cpp})

add_executable(eomgen cli/main.cpp cli/info.cpp cli/identify.cpp cli/output.cpp cli/pdflatex.cpp)
target_compile_definitions(eomgen PRIVATE EOMGEN_VERSION="${PROJECT_VERSION}")
add_executable(eomgen::eomgen ALIAS eomgen)
target_link_libraries(eomgen PRIVATE eomgen_core fmt::fmt CLI11::CLI11 eomgen_warnings)
install(TARGETS eomgen EXPORT eomgenTargets)
