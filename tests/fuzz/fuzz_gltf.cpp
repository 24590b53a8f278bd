// libFuzzer target: bytes as a .gltf (JSON) or .glb (by the "glTF" magic) file, from memory.
#include <fdphong/io.hpp>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto scene = fdphong::io::loadGltfFromMemory(data, size, "fuzz.gltf");
  if (scene) {
    for (auto& o : scene->objects)
      if (!o.mesh.validate()) __builtin_trap();  // a loaded scene must always be valid
  }
  return 0;
}
