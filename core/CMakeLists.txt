# Core libraries, static and position-independent so plugins and the host can both link them.
# Includes are spelled from the repository root: #include "core/math/gaussian.hpp".
function(mimic_core_library name)
  cmake_parse_arguments(L "" "DIR" "LIBRARIES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${L_DIR}/*.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:include/mimic>)
    target_link_libraries(${name} PUBLIC ${L_LIBRARIES} PRIVATE $<BUILD_INTERFACE:mimic_warnings>)
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:include/mimic>)
    target_link_libraries(${name} INTERFACE ${L_LIBRARIES})
  endif()
endfunction()

# The layers, bottom up: errors; demonstrations as signals (containers, differentiation,
# resampling); the paper's math (Eigen only: Gaussians, EM, HMM, GMR, DTW, linear systems);
# robot kinematics (URDF, KDL);
# data sources (files, the VITE generator, perturbations); evaluation (metrics); the plugin SDK;
# the host's runtime.
mimic_core_library(mimic_common DIR common LIBRARIES Eigen3::Eigen)
# Parameter tables and schemas (toml++): declared once, validated, described, read typed.
mimic_core_library(mimic_params DIR params LIBRARIES mimic_common tomlplusplus::tomlplusplus)
mimic_core_library(mimic_signal DIR signal LIBRARIES mimic_common Eigen3::Eigen)
mimic_core_library(mimic_math DIR math LIBRARIES mimic_common Eigen3::Eigen)
# Robot kinematics from URDF (KDL, urdfdom): chains, damped least squares, IK refined by Ceres.
mimic_core_library(mimic_kinematics DIR kinematics
  LIBRARIES mimic_common Eigen3::Eigen PkgConfig::KDL urdfdom::urdfdom_model Ceres::ceres)
mimic_core_library(mimic_data DIR data LIBRARIES mimic_signal mimic_math PkgConfig::MATIO ZLIB::ZLIB)
mimic_core_library(mimic_eval DIR eval LIBRARIES mimic_data mimic_math)
# The plugin SDK (installed): the C ABI, errors, demonstrations and the math its headers name;
# nothing of data loading.
mimic_core_library(mimic_sdk DIR sdk LIBRARIES mimic_interfaces mimic_common mimic_params
  mimic_signal mimic_math tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
# The host's runtime reaches plugins through the C ABI only: it does not link the SDK.
mimic_core_library(mimic_runtime DIR runtime
  LIBRARIES mimic_interfaces mimic_params mimic_eval mimic_data Boost::filesystem ${CMAKE_DL_LIBS}
            spdlog::spdlog nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
target_compile_definitions(mimic_runtime PRIVATE
  MIMIC_VERSION="${PROJECT_VERSION}"
  MIMIC_BUILD_DIR="${CMAKE_BINARY_DIR}"
  MIMIC_BUILD_PLUGIN_DIR="${MIMIC_BUILD_PLUGIN_DIR}"
  MIMIC_INSTALL_PLUGIN_DIR="${MIMIC_INSTALL_PLUGIN_DIR}")
