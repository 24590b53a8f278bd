// src/io/load_util.hpp: helpers the glTF and OBJ loaders share (private to src/io).
#pragma once

#include <fdphong/mesh.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace fdphong::io::detail {

/// Reads a regular file of at most maxBytes. On failure `why` is "<path>: <problem>".
bool readWholeFile(const std::string& path, std::vector<unsigned char>& out, std::uint64_t maxBytes, std::string& why);

enum class Topology { List, Strip, Fan };

/// Triangle-list indices from a list, strip or fan. A list whose length is not a multiple of 3
/// loses its incomplete last triangle; strips and fans drop the degenerate joining triangles
/// (two equal indices). `warning` says what was dropped, empty when nothing was.
std::vector<std::uint32_t> toTriangleList(const std::vector<std::uint32_t>& indices, Topology topology, std::string& warning);

/// Makes mesh.normals usable: computes them (angle-weighted) when the file had none, otherwise
/// normalises them and replaces zero-length ones with the computed normal. Returns a warning
/// text when normals were replaced, else empty. Never leaves a NaN.
std::string finishNormals(MeshData& mesh, bool hadNormals);

}  // namespace fdphong::io::detail
