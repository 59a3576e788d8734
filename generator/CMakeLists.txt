# The generator: a library (eomgen_core) and a thin CLI (eomgen).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(fmt REQUIRED)

file(GLOB core_sources CONFIGURE_DEPENDS model/*.cpp description/*.cpp symbolic/*.cpp emit/*.cpp)
add_library(eomgen_core STATIC ${core_sources})
add_library(eomgen::core ALIAS eomgen_core)
target_include_directories(eomgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eomgen_core PUBLIC eomgen::runtime PkgConfig::GINAC
                      PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML yaml-cpp fmt::fmt eomgen_warnings)

add_executable(eomgen cli/main.cpp cli/info.cpp)
target_link_libraries(eomgen PRIVATE eomgen_core fmt::fmt eomgen_warnings)
if(TARGET CLI11::CLI11)
  target_link_libraries(eomgen PRIVATE CLI11::CLI11)
endif()
install(TARGETS eomgen)
