find_package(benchmark REQUIRED)
add_executable(runtime_bench runtime_bench.cpp)
target_link_libraries(runtime_bench PRIVATE eomgen::runtime benchmark::benchmark eomgen_warnings)
target_include_directories(runtime_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# g++ 12 warns inside its own AVX-512 intrinsics at -march=native (a known false positive).
target_compile_options(runtime_bench PRIVATE -march=native $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
