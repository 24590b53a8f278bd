// src/io/tinygltf_config.hpp: how fdphong::io includes Debian's tinygltf (private to src/io).
//
// The implementation is compiled once, in tinygltf_impl.cpp, inside fdphong::io (not Debian's
// libtinygltf.so), so that sanitizer and fuzzer builds instrument the parser too. Images are
// decoded through fdphong::decodeImage (the project's one stb_image), never tinygltf's own stb.
// tiny_gltf.h comes from a SYSTEM include directory (src/io/CMakeLists.txt): its own warnings
// are not reported against fdphong.
#pragma once

#ifndef TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE
#endif
#ifndef TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif

#include <tiny_gltf.h>
