# An outside host that keeps its own GL buffers at binding point 0 and gives fdphong other
# binding points (atomic counters 3, uniform block 5): built against the installed package.
cmake_minimum_required(VERSION 3.18)
project(bindings_host CXX)
find_package(fdphong CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HOST REQUIRED IMPORTED_TARGET epoxy)
add_executable(bindings_host bindings_host.cpp)
target_link_libraries(bindings_host PRIVATE fdphong::fdphong PkgConfig::HOST)
