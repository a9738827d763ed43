# mimic: learning and reproducing gestures by imitation with HMM + GMR dynamical systems
# (Calinon et al.). One host, plugins through a plain C ABI. See README.md.
cmake_minimum_required(VERSION 3.25)
project(mimic VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MIMIC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MIMIC_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(MIMIC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets (tests/fuzz; clang only): every library and plugin compiled with coverage
# for the fuzzer. cmake -C cmake/presets/fuzz.cmake sets this with the rest of a fuzz build.
option(MIMIC_FUZZ "Build the libFuzzer targets (clang)" OFF)
# CMake's unity build: each library and plugin compiles its sources in batches, each test binary
# as one translation unit, so that they share the instantiations of Eigen, gtest and
# nlohmann-json, most of a file's compile time (measured: the Release build's compile time falls
# by 30 %, 1106 s to 781 s of CPU). Sources therefore keep their file-local names distinct, or
# share them from a header. Off: one translation unit per file (faster to rebuild one file).
option(MIMIC_UNITY_BUILD "Compile sources in batches (CMake unity build)" ON)
if(MIMIC_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(MimicWarnings)
include(MimicSanitizers)
include(MimicDependencies)
include(MimicPlugin)

# Every plugin .so lands here, so the build tree is itself a plugin path.
set(MIMIC_BUILD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/mimic/plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(MIMIC_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_FULL_LIBDIR}/mimic/plugins)
set(MIMIC_SHARED_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared/data)

add_subdirectory(interfaces)
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(hosts)
include(MimicInstall)

if(MIMIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MIMIC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The AVX2 build of the GMR kernels (core/math/gmr_kernels_avx2.cpp) stays out of the unity
# batches, wherever core/math is compiled (the library, and again for the no-allocation test).
set(mimic_unity_exempt_dirs ${PROJECT_SOURCE_DIR}/core)
if(MIMIC_BUILD_TESTS)
  list(APPEND mimic_unity_exempt_dirs ${PROJECT_SOURCE_DIR}/tests)
endif()
set_source_files_properties(${PROJECT_SOURCE_DIR}/core/math/gmr_kernels_avx2.cpp
  DIRECTORY ${mimic_unity_exempt_dirs} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
