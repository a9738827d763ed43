# All dependencies come from Debian 12 packages (see .ci/run and the README table).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(spdlog REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Ceres 2.1 REQUIRED)  # DMP centres and LWR bandwidth (least squares)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
# zlib (libmatio's own dependency): the MAT-file structure check inflates compressed variables.
find_package(ZLIB REQUIRED)
# Robot kinematics: Orocos KDL (chains, forward kinematics, Jacobians) and urdfdom (URDF).
pkg_check_modules(KDL REQUIRED IMPORTED_TARGET orocos-kdl)
find_package(urdfdom REQUIRED)
# The robots' simulated backend. Debian's mujoco::mujoco target names /usr/include/libqhull_r,
# which only libqhull-dev creates; the library and its header are all mimic needs.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(mimic_mujoco INTERFACE)
target_include_directories(mimic_mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(mimic_mujoco INTERFACE ${MUJOCO_LIBRARY})
if(MIMIC_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(MIMIC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
