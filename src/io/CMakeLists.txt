# fdphong::io: glTF (tinygltf) and OBJ (tinyobjloader) loaders, builtin scenes. No GL.
#
# Debian ships tinygltf and tinyobjloader as shared libraries, but fdphong::io compiles both
# implementations from Debian's headers in its own translation units (tinygltf_impl.cpp,
# tinyobj_impl.cpp) instead of linking libtinygltf.so / libtinyobjloader.so: sanitizer and libFuzzer
# builds then instrument the parsers too, and tinygltf uses fdphong's stb_image (through
# fdphong::decodeImage) rather than a second copy. find_package() still locates the headers.
find_package(TinyGLTF CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_path(FDPHONG_TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
get_target_property(_fdphong_tinyobj_inc tinyobjloader::tinyobjloader INTERFACE_INCLUDE_DIRECTORIES)
find_path(FDPHONG_TINYOBJ_INCLUDE_DIR tiny_obj_loader.h HINTS ${_fdphong_tinyobj_inc} REQUIRED)
find_path(FDPHONG_NLOHMANN_INCLUDE_DIR nlohmann/json.hpp REQUIRED)

add_library(fdphong_io
  scene.cpp
  builtin.cpp
  gltf.cpp
  gltf_fields.cpp
  gltf_input.cpp
  gltf_reader.cpp
  obj.cpp
  obj_numbers.cpp
  tinygltf_impl.cpp
  tinyobj_impl.cpp
  load_util.cpp
  write.cpp)
add_library(fdphong::io ALIAS fdphong_io)
set_target_properties(fdphong_io PROPERTIES EXPORT_NAME io OUTPUT_NAME fdphong-io)
target_include_directories(fdphong_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(fdphong_io SYSTEM PRIVATE
  ${FDPHONG_TINYGLTF_INCLUDE_DIR} ${FDPHONG_TINYOBJ_INCLUDE_DIR} ${FDPHONG_NLOHMANN_INCLUDE_DIR})
# Public headers of io use fdphong's value types (MeshData, Material, Mat4); the math and mesh
# validation code lives in the core library.
target_link_libraries(fdphong_io PUBLIC fdphong fdphong_image)
fdphong_warnings(fdphong_io)
install(TARGETS fdphong_io EXPORT fdphongTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
