# A fuzzing build, as an initial cache (`cmake -C cmake/presets/fuzz.cmake -S . -B build-fuzz
# -G Ninja`): clang, libFuzzer coverage in every library and plugin, AddressSanitizer and
# UndefinedBehaviorSanitizer, assertions on, line tables for the reports, no tests or
# benchmarks. The targets land in build-fuzz/fuzz; tests/fuzz/run.sh runs them (README,
# "Reliability"). A CMake preset file would sit at the repository's top level, which keeps to
# the folders the project was asked for; an initial-cache script does the same job from here.
set(CMAKE_C_COMPILER clang CACHE STRING "")
set(CMAKE_CXX_COMPILER clang++ CACHE STRING "")
set(CMAKE_BUILD_TYPE Debug CACHE STRING "")
set(CMAKE_C_FLAGS_DEBUG "-g1" CACHE STRING "")
set(CMAKE_CXX_FLAGS_DEBUG "-g1" CACHE STRING "")
set(MIMIC_SANITIZE ON CACHE BOOL "")
set(MIMIC_FUZZ ON CACHE BOOL "")
set(MIMIC_BUILD_TESTS OFF CACHE BOOL "")
set(MIMIC_BUILD_BENCHMARKS OFF CACHE BOOL "")
# LLVM's linker (Debian's lld, .ci/setup): the ASan binaries link about 4x faster than with GNU
# ld, some 100 s of CI's sanitizer build (117 links).
set(CMAKE_EXE_LINKER_FLAGS "-fuse-ld=lld" CACHE STRING "")
set(CMAKE_SHARED_LINKER_FLAGS "-fuse-ld=lld" CACHE STRING "")
set(CMAKE_MODULE_LINKER_FLAGS "-fuse-ld=lld" CACHE STRING "")
