// libFuzzer target: OBJ text; everything after a line "#MTL" is the material library.
#include <fdphong/io.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size), mtl;
  auto split = text.find("\n#MTL\n");
  if (split != std::string::npos) {
    mtl = text.substr(split + 6);
    text.resize(split + 1);
  }
  auto scene = fdphong::io::loadObjFromMemory(text.data(), text.size(), "fuzz.obj", mtl);
  if (scene) {
    for (auto& o : scene->objects)
      if (!o.mesh.validate()) __builtin_trap();
  }
  return 0;
}
