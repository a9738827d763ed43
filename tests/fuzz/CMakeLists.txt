# libFuzzer targets (MIMIC_FUZZ=ON; clang, with AddressSanitizer and UndefinedBehaviorSanitizer
# from MIMIC_SANITIZE). Every library and plugin of the build is compiled with
# -fsanitize=fuzzer-no-link (cmake/MimicSanitizers.cmake) so that the fuzzer sees the coverage of
# the code it drives; each target links libFuzzer's main. tests/fuzz/run.sh builds the seed
# corpora from the shipped files and runs them; README "Reliability" says how.
set(fuzz_dir ${CMAKE_BINARY_DIR}/fuzz)

function(mimic_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBRARIES;DEFINITIONS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${fuzz_dir} UNITY_BUILD OFF)
  target_link_libraries(${name} PRIVATE ${F_LIBRARIES} mimic_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE MIMIC_BUILD_PLUGIN_DIR="${MIMIC_BUILD_PLUGIN_DIR}"
                                             ${F_DEFINITIONS})
  list(APPEND MIMIC_FUZZ_TARGETS ${name})
  set(MIMIC_FUZZ_TARGETS ${MIMIC_FUZZ_TARGETS} PARENT_SCOPE)
endfunction()

mimic_add_fuzzer(fuzz_pipeline SOURCES fuzz_pipeline.cpp LIBRARIES mimic_runtime)
mimic_add_fuzzer(fuzz_param_schema SOURCES fuzz_param_schema.cpp LIBRARIES mimic_runtime)
mimic_add_fuzzer(fuzz_csv SOURCES fuzz_csv.cpp LIBRARIES mimic_runtime)
mimic_add_fuzzer(fuzz_mat SOURCES fuzz_mat.cpp LIBRARIES mimic_runtime)
mimic_add_fuzzer(fuzz_plugin_file SOURCES fuzz_plugin_file.cpp LIBRARIES mimic_runtime)
mimic_add_fuzzer(fuzz_plugin_descriptor SOURCES fuzz_plugin_descriptor.cpp LIBRARIES mimic_runtime)
mimic_add_fuzzer(fuzz_robot_description SOURCES fuzz_robot_description.cpp
  LIBRARIES mimic_runtime mimic_kinematics)
# One model-file target per encoder plugin, each loading the plugin of the build tree.
foreach(encoder hmm tgmr dmp lwr lwpr)
  mimic_add_fuzzer(fuzz_model_${encoder} SOURCES fuzz_model_file.cpp
    LIBRARIES mimic_runtime mimic_sdk DEFINITIONS MIMIC_FUZZ_ENCODER="${encoder}")
endforeach()
add_custom_target(mimic_fuzzers DEPENDS ${MIMIC_FUZZ_TARGETS})
# The plugins the pipeline and model targets load.
add_dependencies(mimic_fuzzers mimic)
