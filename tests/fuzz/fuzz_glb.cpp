// libFuzzer target for the GLB path: the input is split into a JSON chunk and a BIN chunk and
// wrapped in a well-formed GLB header, so the fuzzer spends its time on accessors and buffer
// views against real binary data rather than on the container. Byte 0..1: JSON length.
#include <fdphong/io.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace {
void put32(std::vector<std::uint8_t>& v, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) v.push_back(std::uint8_t(x >> (8 * i)));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  std::size_t jsonLength = std::size_t(data[0]) | std::size_t(data[1]) << 8;
  data += 2;
  size -= 2;
  if (jsonLength > size) jsonLength = size;
  std::vector<std::uint8_t> json(data, data + jsonLength), bin(data + jsonLength, data + size);
  while (json.size() % 4) json.push_back(' ');
  while (bin.size() % 4) bin.push_back(0);
  std::vector<std::uint8_t> glb = {'g', 'l', 'T', 'F'};
  put32(glb, 2);
  put32(glb, std::uint32_t(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
  put32(glb, std::uint32_t(json.size()));
  put32(glb, 0x4E4F534Au);
  glb.insert(glb.end(), json.begin(), json.end());
  if (!bin.empty()) {
    put32(glb, std::uint32_t(bin.size()));
    put32(glb, 0x004E4942u);
    glb.insert(glb.end(), bin.begin(), bin.end());
  }
  auto scene = fdphong::io::loadGltfFromMemory(glb.data(), glb.size(), "fuzz.glb");
  if (scene) {
    for (auto& o : scene->objects)
      if (!o.mesh.validate()) __builtin_trap();
  }
  return 0;
}
