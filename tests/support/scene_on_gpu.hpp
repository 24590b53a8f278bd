// A whole scene (every object with its material, texture and transform) uploaded for GL tests,
// framed by a fixed camera, and drawn by one Renderer: the golden and quality tests' host.
#pragma once

#include "drawing.hpp"

#include <fdphong/io.hpp>
#include <fdphong/renderer.hpp>

#include <memory>
#include <string>
#include <vector>

namespace fdphong::testing {

struct SceneOnGpu {
  io::Scene scene;
  std::vector<Mesh> meshes;
  std::vector<Texture> textures;
  Camera camera;
};

/// A scene of one object, `mesh` with the default material, its bounds computed.
io::Scene singleObjectScene(const std::string& name, MeshData mesh);

/// Uploads `scene` and frames its bounds from azimuth 30, elevation 25 for a width x height target.
std::unique_ptr<SceneOnGpu> uploadScene(io::Scene scene, int width, int height);
/// io::loadScene(source) (a file or builtin:NAME), uploaded; null (and a test failure) if it fails.
std::unique_ptr<SceneOnGpu> loadSceneOnGpu(const std::string& source, int width, int height);

/// testLights(count) placed around the scene's bounds (scaled by its radius, about its centre).
std::vector<Light> lightsFor(const SceneOnGpu& s, int count = 3);

/// Every object of the scene, each with its material and texture, under `lights`: the image and
/// the summed Stats.
Frame renderScene(SceneOnGpu& s, const Config& config, OffscreenTarget& target, const std::vector<Light>& lights);

}  // namespace fdphong::testing
