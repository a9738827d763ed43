# The installable SDK: the C ABI headers, the SDK headers and static libraries, the CMake
# package (mimicConfig.cmake, its version file, mimic::interfaces, mimic::sdk and
# mimic_add_plugin()), mimic.pc for plain-C plugins; the host and plugins install themselves.
include(CMakePackageConfigHelpers)

# The ABI major, read from the header (the one source of it).
file(STRINGS ${PROJECT_SOURCE_DIR}/interfaces/mimic/abi.h abi_line REGEX "#define MIMIC_ABI_MAJOR ")
string(REGEX MATCH "[0-9]+" MIMIC_ABI_MAJOR "${abi_line}")

# SDK headers keep their repository paths under include/mimic (#include "core/sdk/encoder.hpp").
set(sdk_header_root ${CMAKE_INSTALL_INCLUDEDIR}/mimic)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/common ${PROJECT_SOURCE_DIR}/core/params
                  ${PROJECT_SOURCE_DIR}/core/signal
                  ${PROJECT_SOURCE_DIR}/core/math ${PROJECT_SOURCE_DIR}/core/sdk
        DESTINATION ${sdk_header_root}/core FILES_MATCHING PATTERN "*.hpp"
        PATTERN "nomalloc" EXCLUDE)

set_target_properties(mimic_interfaces PROPERTIES EXPORT_NAME interfaces)
set_target_properties(mimic_common PROPERTIES EXPORT_NAME common)
set_target_properties(mimic_params PROPERTIES EXPORT_NAME params)
set_target_properties(mimic_signal PROPERTIES EXPORT_NAME signal)
set_target_properties(mimic_math PROPERTIES EXPORT_NAME math)
set_target_properties(mimic_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS mimic_interfaces mimic_common mimic_params mimic_signal mimic_math mimic_sdk EXPORT mimicTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${sdk_header_root})

set(cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/mimic)
install(EXPORT mimicTargets NAMESPACE mimic:: DESTINATION ${cmake_dir})
set(MIMIC_INSTALL_PLUGIN_RELDIR ${CMAKE_INSTALL_LIBDIR}/mimic/plugins)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mimicConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mimicConfig.cmake INSTALL_DESTINATION ${cmake_dir}
  PATH_VARS MIMIC_INSTALL_PLUGIN_RELDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mimicConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mimicConfig.cmake ${PROJECT_BINARY_DIR}/mimicConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/MimicAddPlugin.cmake
        DESTINATION ${cmake_dir})
# Relocatable: the prefix is found from the .pc file's own folder (cmake --install --prefix X).
file(RELATIVE_PATH pc_to_prefix "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
set(MIMIC_PC_PREFIX "\${pcfiledir}/${pc_to_prefix}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/mimic.pc.in ${PROJECT_BINARY_DIR}/mimic.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/mimic.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
