# ASan + UBSan for the whole build (MIMIC_SANITIZE=ON); CI runs the suite twice, with and without.
if(MIMIC_SANITIZE)
  # -O1 as the sanitizers' documentation recommends: Eigen-heavy code at -O0 runs some 30 times
  # slower, which the VITE evaluations and the LWPR fits cannot afford. Assertions stay on.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1)
  add_link_options(-fsanitize=address,undefined)
endif()
# Coverage for libFuzzer in every library and plugin (MIMIC_FUZZ=ON); the targets themselves
# link -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt). libFuzzer ships with clang only.
if(MIMIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MIMIC_FUZZ needs clang (libFuzzer): configure with "
                        "-C cmake/presets/fuzz.cmake, or CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
