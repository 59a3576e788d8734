# EOMGEN_SANITIZE: every target of the build compiled and linked with ASan and UBSan, any report
# fatal (-fno-sanitize-recover), and every executable carrying the sanitizers' default options and
# the LeakSanitizer suppressions of lsan.supp, so the same settings hold wherever it runs: in
# ctest, as the CLI a test starts, at build time in eomgen_generate(), or by hand.
set(eomgen_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(${eomgen_sanitize_flags})
add_link_options(${eomgen_sanitize_flags})

file(READ ${CMAKE_CURRENT_LIST_DIR}/lsan.supp eomgen_lsan_suppressions)
string(REPLACE "\\" "\\\\" eomgen_lsan_suppressions "${eomgen_lsan_suppressions}")
string(REPLACE "\"" "\\\"" eomgen_lsan_suppressions "${eomgen_lsan_suppressions}")
string(REPLACE "\n" "\\n\"\n    \"" eomgen_lsan_suppressions "${eomgen_lsan_suppressions}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/sanitizer_defaults.cpp.in
               ${PROJECT_BINARY_DIR}/sanitizer_defaults.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/lsan.supp)
add_library(eomgen_sanitizer_defaults OBJECT ${PROJECT_BINARY_DIR}/sanitizer_defaults.cpp)
link_libraries(eomgen_sanitizer_defaults)  # every target defined after this
