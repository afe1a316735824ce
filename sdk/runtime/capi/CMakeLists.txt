# c2g2_capi: the C ABI as a shared library, libc2g2.so (the target is not
# called c2g2 because that is the command line). The runtime and, when it is
# built, the plugin (plugin/CMakeLists.txt adds its sources) are linked in
# privately; hidden visibility plus a version script export c2g2_* only, so no
# libtorch or C++ symbol leaks into a host engine.
include(GNUInstallDirs)

add_library(c2g2_capi SHARED
  capi_guard.cpp
  capi_isa.cpp
  capi_log.cpp
  capi_version.cpp
  capi_model.cpp
  capi_motion.cpp
  capi_session.cpp
  capi_pins.cpp
  capi_reference.cpp
  capi_onsets.cpp
  capi_stream.cpp
  capi_structs.cpp
)
target_include_directories(c2g2_capi PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/sdk/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The struct table knows the plugin's structs too (header facts only).
target_include_directories(c2g2_capi PRIVATE ${PROJECT_SOURCE_DIR}/plugin/include)
target_link_libraries(c2g2_capi PRIVATE c2g2_runtime c2g2_torch)
# The name an installed package gives it, for in-tree users (viewer/).
add_library(c2g2::c2g2 ALIAS c2g2_capi)
target_compile_definitions(c2g2_capi PRIVATE C2G2_BUILD INTERFACE C2G2_SHARED)
set(c2g2_capi_map ${CMAKE_CURRENT_SOURCE_DIR}/c2g2.map)
target_link_options(c2g2_capi PRIVATE "LINKER:--version-script=${c2g2_capi_map}" "LINKER:--no-undefined")
set_target_properties(c2g2_capi PROPERTIES
  OUTPUT_NAME c2g2
  EXPORT_NAME c2g2
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${c2g2_capi_map}
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Installation (component c2g2): the library, both public headers, a CMake
# package (find_package(c2g2) -> c2g2::c2g2) and a pkg-config file.
include(CMakePackageConfigHelpers)
set(c2g2_capi_headers ${PROJECT_SOURCE_DIR}/sdk/include/c2g2/c2g2.h ${PROJECT_SOURCE_DIR}/sdk/include/c2g2/c2g2.hpp)
if(C2G2_BUILD_PLUGIN)
  list(APPEND c2g2_capi_headers ${PROJECT_SOURCE_DIR}/plugin/include/c2g2/c2g2_plugin.h
       ${PROJECT_SOURCE_DIR}/plugin/include/c2g2/c2g2_plugin.hpp)
endif()
install(TARGETS c2g2_capi EXPORT c2g2Targets COMPONENT c2g2
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${c2g2_capi_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/c2g2 COMPONENT c2g2)
install(EXPORT c2g2Targets NAMESPACE c2g2:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/c2g2 COMPONENT c2g2)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/c2g2Config.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/c2g2Config.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/c2g2)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/c2g2ConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/c2g2Config.cmake ${CMAKE_CURRENT_BINARY_DIR}/c2g2ConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/c2g2 COMPONENT c2g2)
# Relocatable: the prefix is found from where the .pc file lies.
file(RELATIVE_PATH c2g2_pc_to_prefix "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(${PROJECT_SOURCE_DIR}/cmake/c2g2.pc.in ${CMAKE_CURRENT_BINARY_DIR}/c2g2.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/c2g2.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT c2g2)
