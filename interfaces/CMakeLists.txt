# The C ABI: headers only, plain C11, no dependencies beyond <stdint.h>/<stddef.h>.
add_library(mimic_interfaces INTERFACE)
target_include_directories(mimic_interfaces INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
install(DIRECTORY mimic DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
