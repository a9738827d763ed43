# The robot arms of the paper (Sec. IV-VI): icub, wam and hoap3 in one library, each with the
# URDF of configs/robots built in.
set(embedded "")
foreach(robot icub wam hoap3)
  set(urdf ${PROJECT_SOURCE_DIR}/configs/robots/${robot}.urdf)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${robot}_urdf.cpp)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${urdf} -DOUTPUT=${out} -DNAME=mimic_${robot}_urdf
            -P ${PROJECT_SOURCE_DIR}/cmake/MimicEmbed.cmake
    DEPENDS ${urdf} ${PROJECT_SOURCE_DIR}/cmake/MimicEmbed.cmake
    COMMENT "Embedding configs/robots/${robot}.urdf")
  list(APPEND embedded ${out})
endforeach()
mimic_add_plugin(arms KIND robot
  SOURCES arms.cpp arm_settings.cpp kinematic_arm.cpp mujoco_simulation.cpp ${embedded}
  LIBRARIES mimic_sdk mimic_kinematics mimic_mujoco)
