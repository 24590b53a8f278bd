#include <fdphong/io.hpp>
namespace fdphong::io {
// Placeholder until the tinyobjloader loader lands; refuses clearly instead of pretending.
Result<Scene> loadObj(const std::string& path) { return Error{path + ": OBJ loading is not built yet"}; }
}  // namespace fdphong::io
