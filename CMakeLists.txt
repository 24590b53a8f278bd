cmake_minimum_required(VERSION 3.19)
project(fdphong VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Forward-difference subdivision that approximates Phong shading in GL tessellation shaders")

# Options default to ON only when fdphong is the top-level project (GLFW's convention), so a parent
# project that add_subdirectory()s fdphong gets just the library.
set(_fdphong_top OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_fdphong_top ON)
endif()
option(FDPHONG_BUILD_TESTS "Build the fdphong tests" ${_fdphong_top})
option(FDPHONG_BUILD_TOOLS "Build fdphong-render, fdphong-ref and fdphong-bench" ${_fdphong_top})
option(FDPHONG_BUILD_VIEWER "Build fdphong-viewer (GLFW + Dear ImGui)" ${_fdphong_top})
option(FDPHONG_BUILD_IO "Build fdphong::io (glTF and OBJ loaders, builtin scenes)" ON)
option(FDPHONG_WITH_OSMESA "Build the OSMesa headless backend beside EGL" ON)
option(FDPHONG_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(FDPHONG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(_fdphong_top)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
  endif()
endif()

if(FDPHONG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FdphongWarnings)
include(FdphongLibrary)

find_package(PkgConfig REQUIRED)
# The cluster tier's meshlets (src/shading/clusters.cpp); Debian's libmeshoptimizer-dev.
find_package(meshoptimizer CONFIG REQUIRED)

add_subdirectory(src/types)
add_subdirectory(src/image)
add_subdirectory(src/reference)
add_subdirectory(src)
add_subdirectory(src/headless)
if(FDPHONG_BUILD_IO)
  add_subdirectory(src/io)
endif()
if(FDPHONG_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(FDPHONG_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
if(FDPHONG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install + package config so an outside project can find_package(fdphong CONFIG); each library
# also installs a pkg-config file (lib/pkgconfig/fdphong*.pc, cmake/FdphongLibrary.cmake).
include(CMakePackageConfigHelpers)
install(DIRECTORY include/fdphong DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT fdphongTargets NAMESPACE fdphong:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fdphong)
configure_package_config_file(cmake/fdphongConfig.cmake.in
  ${PROJECT_BINARY_DIR}/fdphongConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fdphong)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fdphongConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fdphongConfig.cmake ${PROJECT_BINARY_DIR}/fdphongConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fdphong)
install(DIRECTORY shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fdphong/shaders)
