# fdphong::io: glTF (tinygltf) and OBJ (tinyobjloader) loaders, builtin scenes. No GL: it links
# only the value types (fdphong::types) and images (fdphong::image), never the GL core.
#
# Debian ships tinygltf and tinyobjloader as shared libraries, but fdphong::io compiles both
# implementations from Debian's headers in its own translation units (tinygltf_impl.cpp,
# tinyobj_impl.cpp) instead of linking libtinygltf.so / libtinyobjloader.so: sanitizer and libFuzzer
# builds then instrument the parsers too, and tinygltf uses fdphong's stb_image (through
# fdphong::decodeImage) rather than a second copy. find_package() still locates the headers, which
# are included as SYSTEM headers: their warnings are not fdphong's.
find_package(TinyGLTF CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_path(FDPHONG_TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
get_target_property(_fdphong_tinyobj_inc tinyobjloader::tinyobjloader INTERFACE_INCLUDE_DIRECTORIES)
find_path(FDPHONG_TINYOBJ_INCLUDE_DIR tiny_obj_loader.h HINTS ${_fdphong_tinyobj_inc} REQUIRED)
find_path(FDPHONG_NLOHMANN_INCLUDE_DIR nlohmann/json.hpp REQUIRED)

fdphong_add_library(fdphong_io EXPORT_NAME io
  DESCRIPTION "fdphong io: glTF and OBJ loaders, builtin scenes, writers (no GL)"
  LINK_PUBLIC fdphong_types fdphong_image
  SOURCES
    scene.cpp
    builtin.cpp
    corpus.cpp
    gltf.cpp
    gltf_fields.cpp
    gltf_material.cpp
    gltf_input.cpp
    gltf_reader.cpp
    obj.cpp
    obj_centres.cpp
    obj_numbers.cpp
    polygon.cpp
    tinygltf_impl.cpp
    tinyobj_impl.cpp
    load_util.cpp
    write.cpp)
target_include_directories(fdphong_io SYSTEM PRIVATE
  ${FDPHONG_TINYGLTF_INCLUDE_DIR} ${FDPHONG_TINYOBJ_INCLUDE_DIR} ${FDPHONG_NLOHMANN_INCLUDE_DIR})
