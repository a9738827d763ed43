# mimic_plugin_module(<target> KIND encoder|controller|robot SOURCES ... [LIBRARIES ...]
#                     INTERFACE <the C ABI target> [OUTPUT_DIR dir])
#
# The one way a plugin library is built, in this tree and out of it (installed with the SDK as
# part of mimicConfig.cmake): a MODULE named mimic_<kind>_<target>.so, hidden visibility, so that
# its only exported symbol is the entry `mimic_plugin_entry`.
function(mimic_plugin_module target)
  cmake_parse_arguments(P "" "KIND;OUTPUT_DIR;INTERFACE" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT P_KIND MATCHES "^(encoder|controller|robot)$")
    message(FATAL_ERROR "mimic_add_plugin(${target}): KIND must be encoder, controller or robot")
  endif()
  add_library(${target} MODULE ${P_SOURCES})
  target_link_libraries(${target} PRIVATE ${P_INTERFACE} ${P_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "mimic_${P_KIND}_${target}"
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON)
  if(P_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIR})
  endif()
endfunction()
