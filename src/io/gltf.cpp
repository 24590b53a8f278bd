#include <fdphong/io.hpp>
namespace fdphong::io {
// Placeholder until the tinygltf loader lands; refuses clearly instead of pretending.
Result<Scene> loadGltf(const std::string& path) { return Error{path + ": glTF loading is not built yet"}; }
}  // namespace fdphong::io
