// The lean peers: per-pixel Phong (phong-lean) and per-vertex Gouraud (gouraud-lean) as a
// hand-written single-purpose shader would do them for exactly the view's light set (see
// lean_shaders.hpp), drawing the library's meshes (tools::GpuScene VAOs) with their transforms and
// materials. Like the CPU recursive peer they draw through their own GL loader, libepoxy, on the
// context fdphong runs in (EGL only: epoxy does not know OSMesa), and share no shader code with
// the library: they show what fdphong's Phong and Gouraud modes cost over "just write a shader".
#pragma once

#include "lean_shaders.hpp"
#include "scene_view.hpp"

#include <fdphong/renderer.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fdphong::bench {

class LeanPeer {
 public:
  /// Needs the GL context current.
  static Result<std::unique_ptr<LeanPeer>> create();
  ~LeanPeer();

  /// Draws every object of `scene` into the bound framebuffer: depth test LESS, back faces culled
  /// unless the material is two-sided, as the library's Phong and Gouraud modes. Programs are
  /// generated and compiled on first use for each light set and variant (the warm-up frame).
  /// `stats`: patches = triangles submitted, primitivesGenerated (GL_PRIMITIVES_GENERATED),
  /// drawCalls, gpuMilliseconds (GL_TIME_ELAPSED around the frame's draws).
  Status draw(const tools::GpuScene& scene, const Camera& camera, const std::vector<Light>& lights,
              float shininessOverride, bool perPixel, Stats& stats);

 private:
  struct GroupLocations {
    std::int32_t position = -1, colour = -1, direction = -1, cone = -1, attenuation = -1;
  };
  struct Program {
    std::uint32_t id = 0;
    std::int32_t modelView = -1, projection = -1, normalMatrix = -1;
    std::int32_t ambient = -1, diffuse = -1, specular = -1, shininess = -1, baseColour = -1;
    GroupLocations groups[lean::kLightKinds];
    std::uint64_t lightsFrame = 0;  ///< the frame whose lights it holds
  };

  LeanPeer() = default;
  Result<Program*> program(const lean::LightSet& lights, const lean::Variant& variant);
  void uploadLights(Program& p, const lean::LightSet& lights) const;

  std::map<std::string, Program> programs_;  ///< by the generated sources
  std::uint32_t timeQuery_ = 0, primitivesQuery_ = 0;
  std::uint64_t frame_ = 0;
};

}  // namespace fdphong::bench
