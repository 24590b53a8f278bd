# fdphong_toolkit: what the command-line tools and the viewer share (scene upload, default
# camera and lights, the command-line plumbing).
find_package(CLI11 CONFIG REQUIRED)
add_library(fdphong_toolkit STATIC scene_view.cpp command_line.cpp)
target_include_directories(fdphong_toolkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fdphong_toolkit PUBLIC fdphong fdphong_io fdphong_image CLI11::CLI11)
fdphong_warnings(fdphong_toolkit)
