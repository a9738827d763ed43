# Google Benchmark binaries (speed targets, run by hand; CI runs them as a smoke test).
add_executable(mimic_bench_encoders encoders_benchmark.cpp)
target_link_libraries(mimic_bench_encoders PRIVATE mimic_runtime benchmark::benchmark mimic_warnings)
target_compile_definitions(mimic_bench_encoders PRIVATE MIMIC_BUILD_PLUGIN_DIR="${MIMIC_BUILD_PLUGIN_DIR}")
add_dependencies(mimic_bench_encoders mimic)

# The soak (issue 14): 10^7 steps of the reproduction loop; allocations counted as in the tests
# (the counting allocator exported, so the plugins it loads use it too).
add_executable(mimic_bench_soak soak_benchmark.cpp $<TARGET_OBJECTS:mimic_test_alloc>)
target_link_libraries(mimic_bench_soak PRIVATE mimic_runtime benchmark::benchmark mimic_warnings)
target_include_directories(mimic_bench_soak PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(mimic_bench_soak PRIVATE MIMIC_BUILD_PLUGIN_DIR="${MIMIC_BUILD_PLUGIN_DIR}")
set_target_properties(mimic_bench_soak PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(mimic_bench_soak mimic)
