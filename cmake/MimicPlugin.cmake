# mimic_add_plugin(<target> KIND encoder|controller|robot SOURCES ... [LIBRARIES ...] [OUTPUT_DIR dir])
#
# Builds one plugin shared library named mimic_<kind>_<name>.so into the build
# plugin folder (or OUTPUT_DIR, used by the deliberately broken test fixtures),
# exporting only the entry symbol `mimic_plugin_entry`.
function(mimic_add_plugin target)
  cmake_parse_arguments(P "" "KIND;OUTPUT_DIR" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT P_KIND MATCHES "^(encoder|controller|robot)$")
    message(FATAL_ERROR "mimic_add_plugin(${target}): KIND must be encoder, controller or robot")
  endif()
  if(NOT P_OUTPUT_DIR)
    set(P_OUTPUT_DIR ${MIMIC_BUILD_PLUGIN_DIR})
  endif()
  add_library(${target} MODULE ${P_SOURCES})
  target_link_libraries(${target} PRIVATE mimic_interfaces mimic_warnings ${P_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "mimic_${P_KIND}_${target}"
    LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIR})
  if(P_OUTPUT_DIR STREQUAL MIMIC_BUILD_PLUGIN_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mimic/plugins)
    set_property(GLOBAL APPEND PROPERTY MIMIC_PLUGIN_TARGETS ${target})
  endif()
endfunction()
