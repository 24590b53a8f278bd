# fdphong-viewer: GLFW 3.3 window, Dear ImGui panel (Debian's libimgui-dev, GLFW + OpenGL3 backends
# inside libimgui.a), libepoxy for the viewer's own GL calls. docs/viewer.md.
find_package(glfw3 3.3 CONFIG QUIET)
pkg_check_modules(FDPHONG_VIEWER_DEPS QUIET IMPORTED_TARGET imgui epoxy)
if(NOT glfw3_FOUND OR NOT FDPHONG_VIEWER_DEPS_FOUND OR NOT TARGET fdphong_toolkit)
  message(WARNING "fdphong-viewer is not built: it needs GLFW 3.3 (libglfw3-dev), Dear ImGui (libimgui-dev), "
                  "libepoxy (libepoxy-dev) and FDPHONG_BUILD_TOOLS")
  return()
endif()
find_package(CLI11 CONFIG REQUIRED)

add_executable(fdphong-viewer main.cpp app.cpp input.cpp ui.cpp overlays.cpp screenshot.cpp compositor.cpp orbit.cpp options.cpp)
# libimgui.a first: its GLFW backend needs glfw after it on the link line.
target_link_libraries(fdphong-viewer PRIVATE fdphong_toolkit PkgConfig::FDPHONG_VIEWER_DEPS glfw CLI11::CLI11
                                              ${CMAKE_DL_LIBS})
fdphong_warnings(fdphong-viewer)
install(TARGETS fdphong-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
