// The one translation unit that compiles tinyobjloader's implementation, inside fdphong::io so
// that sanitizer and fuzzer builds instrument the parser too. Like tiny_gltf.h, the header comes
// from a SYSTEM include directory, so its warnings are not fdphong's.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
