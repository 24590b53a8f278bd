#pragma once

#include <fdphong/io.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace iotest {

/// Path of a model from Debian's assimp-testmodels; the test FAILS (not skips) when it is missing.
std::string assimpModel(const std::string& relative);
/// A fresh path under the test's temporary folder.
std::string tempPath(const std::string& name);
void writeFile(const std::string& path, const std::string& text);
void writeFile(const std::string& path, const std::vector<unsigned char>& bytes);
/// Writes `doc` to the file `name` in the temporary folder and loads that file with loadGltf.
fdphong::Result<fdphong::io::Scene> loadJson(const nlohmann::json& doc, const std::string& name);
/// A small valid .gltf (JSON, embedded buffer) for a mesh, parsed so a test can break it.
nlohmann::json boxJson(bool withNormals = true, bool withTexCoords = true);
/// The box's binary buffer (positions, [normals], [texcoords], u32 indices), as encodeGltf lays it out.
std::vector<unsigned char> boxBuffer(bool withNormals = true, bool withTexCoords = true);
/// Checks that `message` names `file` and contains `problem`; returns a gtest-friendly text.
bool mentions(const std::string& message, const std::string& text);
/// The scene's warnings, one a line.
std::string allWarnings(const fdphong::io::Scene& scene);
/// The error of a load that must fail (`name` says which in the failure); when it loaded, the test
/// fails and the result is empty.
std::string loadFailure(const fdphong::Result<fdphong::io::Scene>& scene, const std::string& name);
/// The load succeeded (else the failure carries its error), and then expectUsable(scene).
::testing::AssertionResult loadedUsable(const fdphong::Result<fdphong::io::Scene>& scene);
/// Asserts what every loaded scene must satisfy: valid meshes with unit normals, triangles,
/// shininess in 1..1024, texture indices in range, well-formed textures.
void expectUsable(const fdphong::io::Scene& scene);

}  // namespace iotest
