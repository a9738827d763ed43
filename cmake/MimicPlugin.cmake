# mimic_add_plugin(<target> KIND encoder|controller|robot SOURCES ... [LIBRARIES ...] [OUTPUT_DIR dir])
#
# Builds one plugin library named mimic_<kind>_<name>.so into the build plugin folder (or
# OUTPUT_DIR, used by the test fixtures), exporting only the entry symbol `mimic_plugin_entry`,
# and installs the shipped ones into <prefix>/lib/mimic/plugins. Out of tree, the installed
# mimicConfig.cmake defines the same function over mimic::interfaces.
include(${CMAKE_CURRENT_LIST_DIR}/MimicAddPlugin.cmake)

function(mimic_add_plugin target)
  cmake_parse_arguments(P "" "KIND;OUTPUT_DIR" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT P_OUTPUT_DIR)
    set(P_OUTPUT_DIR ${MIMIC_BUILD_PLUGIN_DIR})
  endif()
  mimic_plugin_module(${target} KIND ${P_KIND} SOURCES ${P_SOURCES}
    LIBRARIES mimic_warnings ${P_LIBRARIES} INTERFACE mimic_interfaces OUTPUT_DIR ${P_OUTPUT_DIR})
  if(P_OUTPUT_DIR STREQUAL MIMIC_BUILD_PLUGIN_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mimic/plugins)
    set_property(GLOBAL APPEND PROPERTY MIMIC_PLUGIN_TARGETS ${target})
  endif()
endfunction()
