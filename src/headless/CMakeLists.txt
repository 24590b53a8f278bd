# fdphong::headless: EGL surfaceless and OSMesa contexts for tests, CLI and benchmark.
pkg_check_modules(FDPHONG_EGL REQUIRED IMPORTED_TARGET egl)
add_library(fdphong_headless headless.cpp)
add_library(fdphong::headless ALIAS fdphong_headless)
set_target_properties(fdphong_headless PROPERTIES EXPORT_NAME headless OUTPUT_NAME fdphong-headless)
target_include_directories(fdphong_headless PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Only EGL/OSMesa symbols are called directly; GL itself is reached through getProcAddress, so
# libOpenGL is never linked and the OSMesa link-order trap cannot bite.
target_link_libraries(fdphong_headless PRIVATE PkgConfig::FDPHONG_EGL)
if(FDPHONG_WITH_OSMESA)
  pkg_check_modules(FDPHONG_OSMESA REQUIRED IMPORTED_TARGET osmesa)
  target_link_libraries(fdphong_headless PRIVATE PkgConfig::FDPHONG_OSMESA)
  target_compile_definitions(fdphong_headless PRIVATE FDPHONG_HAVE_OSMESA=1)
endif()
fdphong_warnings(fdphong_headless)
set(FDPHONG_INSTALL_HEADLESS ON PARENT_SCOPE)
install(TARGETS fdphong_headless EXPORT fdphongTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
