include(GoogleTest)

# mimic_add_gtest(<name> SOURCES ... LIBRARIES ...): one gtest binary, each test a ctest entry.
function(mimic_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(MIMIC_UNITY_BUILD)  # one translation unit per test binary (CMakeLists.txt)
    set_target_properties(${name} PROPERTIES UNITY_BUILD_BATCH_SIZE 0)
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBRARIES} mimic_warnings GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    MIMIC_SHARED_DATA_DIR="${MIMIC_SHARED_DATA_DIR}"
    MIMIC_BUILD_PLUGIN_DIR="${MIMIC_BUILD_PLUGIN_DIR}"
    MIMIC_FIXTURE_DIR="${CMAKE_BINARY_DIR}/tests/fixtures"
    MIMIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(MIMIC_SANITIZE)  # lighter quality evaluations there (tests/support/vite_evaluation.hpp)
    target_compile_definitions(${name} PRIVATE MIMIC_SANITIZE_BUILD)
  endif()
  if(TARGET mimic)
    target_compile_definitions(${name} PRIVATE MIMIC_HOST_BINARY="$<TARGET_FILE:mimic>")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# mimic_add_test_dir(<name> <dir> LIBRARIES ...): every *_test.cpp of a folder in one binary.
function(mimic_add_test_dir name dir)
  cmake_parse_arguments(T "" "" "LIBRARIES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(sources)
    mimic_add_gtest(${name} SOURCES ${sources} LIBRARIES ${T_LIBRARIES})
  endif()
endfunction()

mimic_add_test_dir(mimic_math_tests core/math LIBRARIES mimic_math)
# Proof that the real-time math does not allocate: the core/math sources are compiled again
# into this binary (not linked from mimic_math) with a force-included header that defines
# EIGEN_RUNTIME_NO_MALLOC and a counting eigen_assert in every translation unit, so the guard
# is live inside the library code too, and even under NDEBUG (core/math/nomalloc/eigen_guard.hpp).
# Not in the sanitizer build: it proves an allocation property the Release build already
# proves on the same code, while mimic_math_tests runs that code under ASan + UBSan; compiling
# core/math a second time there cost CI about two minutes.
if(NOT MIMIC_SANITIZE)
  file(GLOB mimic_math_nomalloc_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/math/*.cpp)
  mimic_add_gtest(mimic_math_nomalloc_tests
    SOURCES core/math/nomalloc/nomalloc_test.cpp ${mimic_math_nomalloc_sources}
    LIBRARIES mimic_common)
  target_compile_options(mimic_math_nomalloc_tests PRIVATE
    "SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/core/math/nomalloc/eigen_guard.hpp")
endif()
mimic_add_test_dir(mimic_params_tests core/params LIBRARIES mimic_params)
mimic_add_gtest(mimic_kinematics_tests
  SOURCES core/kinematics/forward_kinematics_test.cpp core/kinematics/jacobian_test.cpp
          core/kinematics/damped_least_squares_test.cpp core/kinematics/inverse_kinematics_test.cpp
          core/kinematics/robot_description_test.cpp
          $<TARGET_OBJECTS:mimic_test_alloc>
  LIBRARIES mimic_kinematics)
mimic_add_test_dir(mimic_signal_tests core/signal LIBRARIES mimic_signal)
mimic_add_test_dir(mimic_data_tests core/data LIBRARIES mimic_data)
mimic_add_test_dir(mimic_eval_tests core/eval LIBRARIES mimic_eval)
mimic_add_test_dir(mimic_sdk_tests core/sdk LIBRARIES mimic_sdk)

add_subdirectory(fixtures)

# Allocation counting (replaces the allocator; not in sanitizer builds).
add_library(mimic_test_alloc OBJECT support/allocation_counter.cpp)
target_link_libraries(mimic_test_alloc PRIVATE mimic_warnings)
if(MIMIC_SANITIZE)
  target_compile_definitions(mimic_test_alloc PRIVATE MIMIC_SANITIZE_BUILD)
endif()
mimic_add_gtest(mimic_allocation_counter_tests
  SOURCES support/allocation_counter_test.cpp $<TARGET_OBJECTS:mimic_test_alloc>)

# The C ABI compiles as C11 (with -Werror) and C++20, with the same layout.
add_library(mimic_abi_c11 OBJECT interfaces/abi_c11.c)
target_link_libraries(mimic_abi_c11 PRIVATE mimic_interfaces)
target_compile_options(mimic_abi_c11 PRIVATE -std=c11 -Wall -Wextra -Wpedantic -Werror)
mimic_add_gtest(mimic_abi_tests SOURCES interfaces/abi_test.cpp $<TARGET_OBJECTS:mimic_abi_c11>
  LIBRARIES mimic_interfaces)
target_compile_options(mimic_abi_tests PRIVATE -Werror)

# Runtime: loader, pipelines, reproduction; needs the plugins and the fixtures built.
mimic_add_test_dir(mimic_runtime_tests core/runtime LIBRARIES mimic_runtime)
if(TARGET mimic_runtime_tests)
  add_dependencies(mimic_runtime_tests mimic mimic_fixtures)
  # The reproduction loop's allocations are counted (reproduction_test.cpp).
  target_sources(mimic_runtime_tests PRIVATE $<TARGET_OBJECTS:mimic_test_alloc>)
  set_target_properties(mimic_runtime_tests PROPERTIES ENABLE_EXPORTS ON)
endif()

# One gtest binary per plugin, loading it through the loader (never linking it).
file(GLOB plugin_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*/*)
foreach(dir ${plugin_test_dirs})
  get_filename_component(name ${dir} NAME)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(sources)
    # mimic_sdk for its model-file helpers (a test writes a file with a valid checksum).
    mimic_add_gtest(mimic_${name}_tests SOURCES ${sources} $<TARGET_OBJECTS:mimic_test_alloc>
      LIBRARIES mimic_runtime mimic_sdk)
    set_target_properties(mimic_${name}_tests PROPERTIES ENABLE_EXPORTS ON)
    add_dependencies(mimic_${name}_tests mimic)
  endif()
endforeach()
# The robot arms' tests compare the plugins with core/kinematics on the same URDF files, and
# MuJoCo's kinematics (the backend's simulation class, compiled in) with KDL's.
if(TARGET mimic_arms_tests)
  target_sources(mimic_arms_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/robots/arms/mujoco_simulation.cpp)
  target_include_directories(mimic_arms_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/robots/arms)
  target_link_libraries(mimic_arms_tests PRIVATE mimic_kinematics mimic_mujoco)
endif()

# The lwr tests check the bandwidth fit's Jacobian on the plugin's local regression, compiled in.
if(TARGET mimic_lwr_tests)
  target_sources(mimic_lwr_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/encoders/lwr/lwr_regression.cpp)
  target_include_directories(mimic_lwr_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/encoders/lwr)
endif()

# End-to-end: the host binary on real pipelines.
mimic_add_test_dir(mimic_host_tests hosts LIBRARIES mimic_runtime)
if(TARGET mimic_host_tests)
  add_dependencies(mimic_host_tests mimic mimic_fixtures)
endif()

if(MIMIC_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# Out of tree, as a third party: install, find_package(mimic), pkg-config, run (issue 9).
add_test(NAME Sdk.OutOfTreePluginsBuildAndRunAgainstTheInstall
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sdk/out_of_tree.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Sdk.OutOfTreePluginsBuildAndRunAgainstTheInstall PROPERTIES TIMEOUT 600)

# The layers of core/ only include downwards (README "Layout").
add_test(NAME Layering.CoreIncludesOnlyGoDown
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake)
