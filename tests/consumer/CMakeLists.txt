# A project outside eomgen that uses the installed package, as a controller project would.
cmake_minimum_required(VERSION 3.20)
project(eomgen_consumer LANGUAGES CXX)
find_package(eomgen REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE eomgen::runtime)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
