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

# mimic beside its peers (issue 13): scikit-learn and numpy through peers/sklearn_peer.py when
# python3-sklearn is installed (checked at run time), OpenCV's EM when libopencv-ml-dev is found
# here. Neither is needed to build or to run it: absent peers are skipped with a message.
add_executable(mimic_bench_peers peers_benchmark.cpp peers_opencv.cpp)
target_link_libraries(mimic_bench_peers PRIVATE mimic_runtime nlohmann_json::nlohmann_json
  mimic_warnings)
target_compile_definitions(mimic_bench_peers PRIVATE
  MIMIC_BUILD_PLUGIN_DIR="${MIMIC_BUILD_PLUGIN_DIR}"
  MIMIC_PEER_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/peers/sklearn_peer.py")
add_dependencies(mimic_bench_peers mimic)
# libopencv-ml-dev ships no CMake package (libopencv-dev does, with every module): its header
# and the two libraries are looked up directly.
find_path(MIMIC_OPENCV_INCLUDE opencv2/ml.hpp PATH_SUFFIXES opencv4)
find_library(MIMIC_OPENCV_ML opencv_ml)
find_library(MIMIC_OPENCV_CORE opencv_core)
if(MIMIC_OPENCV_INCLUDE AND MIMIC_OPENCV_ML AND MIMIC_OPENCV_CORE)
  message(STATUS "mimic_bench_peers: OpenCV's cv::ml::EM found (${MIMIC_OPENCV_ML})")
  target_compile_definitions(mimic_bench_peers PRIVATE MIMIC_HAVE_OPENCV_ML)
  target_link_libraries(mimic_bench_peers PRIVATE ${MIMIC_OPENCV_ML} ${MIMIC_OPENCV_CORE})
  target_include_directories(mimic_bench_peers SYSTEM PRIVATE ${MIMIC_OPENCV_INCLUDE})
endif()
