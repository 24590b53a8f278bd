#include "load_util.hpp"

#include <fdphong/io.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>

namespace fdphong::io::detail {

bool readWholeFile(const std::string& path, std::vector<unsigned char>& out, std::uint64_t maxBytes, std::string& why) {
  std::error_code ec;
  auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    why = path + ": file not found";
    return false;
  }
  if (!std::filesystem::is_regular_file(status)) {
    why = path + ": not a regular file";
    return false;
  }
  std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) {
    why = path + ": cannot read the file size (" + ec.message() + ")";
    return false;
  }
  if (size > maxBytes) {
    why = path + ": the file is larger than " + std::to_string(maxBytes >> 20) + " MiB";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = path + ": cannot open the file for reading";
    return false;
  }
  out.resize(std::size_t(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(out.data()), std::streamsize(size))) {
    why = path + ": reading the file failed";
    return false;
  }
  return true;
}

std::vector<std::uint32_t> toTriangleList(const std::vector<std::uint32_t>& idx, Topology topology,
                                          std::string& warning) {
  std::vector<std::uint32_t> out;
  warning.clear();
  if (topology == Topology::List) {
    std::size_t whole = idx.size() / 3 * 3;
    out.assign(idx.begin(), idx.begin() + std::ptrdiff_t(whole));
    if (whole != idx.size())
      warning = std::to_string(idx.size()) + " indices is not a multiple of 3; the last incomplete triangle is dropped";
    return out;
  }
  if (idx.size() < 3) return out;
  out.reserve((idx.size() - 2) * 3);
  std::size_t dropped = 0;
  for (std::size_t i = 0; i + 2 < idx.size(); ++i) {
    std::uint32_t a, b, c;
    if (topology == Topology::Strip) {
      // glTF / GL order: odd triangles swap their last two vertices to keep the winding.
      a = idx[i];
      b = idx[i + 1 + (i % 2)];
      c = idx[i + 2 - (i % 2)];
    } else {
      a = idx[0];
      b = idx[i + 1];
      c = idx[i + 2];
    }
    if (a == b || b == c || a == c) {
      ++dropped;
      continue;
    }
    out.insert(out.end(), {a, b, c});
  }
  (void)dropped;  // strip restarts are normal, not worth a warning
  return out;
}

namespace {
// Whether finishNormals keeps `n` (normalised): a finite length above 1e-20.
bool usableNormal(const Vec3& n) {
  const float l = length(n);
  return l > 1e-20f && std::isfinite(l);
}
}  // namespace

std::string finishNormals(MeshData& mesh, bool hadNormals, const std::vector<std::uint8_t>* fromFile) {
  if (!hadNormals || mesh.normals.size() != mesh.positions.size()) {
    computeNormals(mesh);
    return {};
  }
  std::size_t replaced = 0;
  MeshData computed;
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
    Vec3& n = mesh.normals[i];
    if (usableNormal(n)) {
      n = n * (1.0f / length(n));
      continue;
    }
    if (computed.normals.empty()) {
      computed.positions = mesh.positions;
      computed.indices = mesh.indices;
      computeNormals(computed);
    }
    n = computed.normals[i];
    replaced += !fromFile || (*fromFile)[i];
  }
  if (replaced == 0) return {};
  return std::to_string(replaced) + " zero-length normals replaced by computed ones";
}

void unweldTriangles(MeshData& mesh) {
  MeshData flat;
  flat.positions.reserve(mesh.indices.size());
  if (!mesh.texCoords.empty()) flat.texCoords.reserve(mesh.indices.size());
  flat.indices.reserve(mesh.indices.size());
  for (std::uint32_t i : mesh.indices) {
    flat.indices.push_back(std::uint32_t(flat.positions.size()));
    flat.positions.push_back(mesh.positions[i]);
    if (!mesh.texCoords.empty()) flat.texCoords.push_back(mesh.texCoords[i]);
  }
  mesh.positions = std::move(flat.positions);
  mesh.texCoords = std::move(flat.texCoords);
  mesh.indices = std::move(flat.indices);
  mesh.normals.clear();
}

}  // namespace fdphong::io::detail
