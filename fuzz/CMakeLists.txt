# libFuzzer targets (EOMGEN_FUZZ): the YAML reader, the URDF reader, the SDF reader, the xacro
# expander, the MJCF reader (MuJoCo's compiler and eomgen's edits before it), the expression
# parser and identify's log reader.
# scripts/fuzz.sh builds and runs them; the inputs they find are kept in regressions/.
add_library(fuzz_readers OBJECT readers.cpp)
target_link_libraries(fuzz_readers PUBLIC eomgen_core PRIVATE eomgen_warnings)
foreach(reader yaml urdf sdf xacro mjcf expression log)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE fuzz_readers eomgen_warnings)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()
