# The host: `mimic run | plugins | describe`.
# The default pipeline (configs/pipelines/default.toml) is embedded at build time.
set(default_pipeline ${PROJECT_SOURCE_DIR}/configs/pipelines/default.toml)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/default_pipeline.cpp)
add_custom_command(OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${default_pipeline} -DOUTPUT=${embedded}
          -P ${PROJECT_SOURCE_DIR}/cmake/MimicEmbed.cmake
  DEPENDS ${default_pipeline} ${PROJECT_SOURCE_DIR}/cmake/MimicEmbed.cmake
  COMMENT "Embedding the default pipeline")
add_executable(mimic main.cpp commands.cpp ${embedded})
target_include_directories(mimic PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mimic PRIVATE MIMIC_VERSION="${PROJECT_VERSION}")
target_link_libraries(mimic PRIVATE mimic_runtime CLI11::CLI11 spdlog::spdlog mimic_warnings)
install(TARGETS mimic RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Building the host builds every plugin, so the build tree is a complete plugin path.
get_property(plugin_targets GLOBAL PROPERTY MIMIC_PLUGIN_TARGETS)
if(plugin_targets)
  add_dependencies(mimic ${plugin_targets})
endif()
