// src/io/load_util.hpp: helpers the glTF and OBJ loaders share (private to src/io).
#pragma once

#include <fdphong/io.hpp>
#include <fdphong/mesh.hpp>

#include <cstdint>
#include <exception>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

namespace fdphong::io::detail {

/// Reads a regular file of at most maxBytes. On failure `why` is "<path>: <problem>".
bool readWholeFile(const std::string& path, std::vector<unsigned char>& out, std::uint64_t maxBytes, std::string& why);

enum class Topology { List, Strip, Fan };

/// Triangle-list indices from a list, strip or fan. A list whose length is not a multiple of 3
/// loses its incomplete last triangle; strips and fans drop the degenerate joining triangles
/// (two equal indices). `warning` says what was dropped, empty when nothing was.
std::vector<std::uint32_t> toTriangleList(const std::vector<std::uint32_t>& indices, Topology topology,
                                          std::string& warning);

/// Makes mesh.normals usable: computes them (angle-weighted) when the file had none, otherwise
/// normalises them and replaces zero-length ones with the computed normal. Returns a warning
/// text when normals were replaced, else empty. Never leaves a NaN.
/// With `fromFile` (1 per vertex whose normal the file gave), the others are computed without a
/// warning: a format whose corners may each have a normal or not (OBJ).
std::string finishNormals(MeshData& mesh, bool hadNormals, const std::vector<std::uint8_t>* fromFile = nullptr);

/// Gives every triangle corners of its own (positions and texture coordinates copied, normals
/// dropped), so that normals computed afterwards are each triangle's own: flat shading.
void unweldTriangles(MeshData& mesh);

/// Runs `load` (a loader's whole work); an exception it lets out (out of memory, a parser's
/// throw) becomes an Error naming `name`, so no loader throws into the host.
template <class Load>
Result<Scene> catchLoadErrors(const std::string& name, Load&& load) {
  try {
    return load();
  } catch (const std::bad_alloc&) {
    return Error{name + ": out of memory while loading"};
  } catch (const std::exception& e) {
    return Error{name + ": " + e.what()};
  }
}

/// Reads the model file `path` (at most maxBytes) and calls load(bytes, folder), folder being
/// the path's parent ("" for a bare file name), all inside catchLoadErrors.
template <class Load>
Result<Scene> loadModelFile(const std::string& path, std::uint64_t maxBytes, Load&& load) {
  return catchLoadErrors(path, [&]() -> Result<Scene> {
    std::vector<unsigned char> bytes;
    std::string why;
    if (!readWholeFile(path, bytes, maxBytes, why)) return Error{why};
    return load(bytes, std::filesystem::path(path).parent_path().string());
  });
}

}  // namespace fdphong::io::detail
