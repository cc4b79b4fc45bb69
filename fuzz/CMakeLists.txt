# libFuzzer targets (configure with the "fuzz" preset: clang, -DENSKOG_FUZZ=ON). The
# library is built with -fsanitize=fuzzer-no-link,address,undefined by the preset; the
# targets link libFuzzer's main. scripts/fuzz builds and runs them.
foreach(target config sweep checkpoint)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE enskog_lib)
  target_compile_definitions(fuzz_${target} PRIVATE ENSKOG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer -Wall -Wextra)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
