// The lean peers' shaders: what "just write a Phong shader" would be for one light set. The light
// count and every light's kind are compile-time constants of the generated GLSL (one
// constant-count loop per kind, no branch on a light's type); positions, directions, colours and
// the material are uniforms. The lighting formula is fdphong's (shaders/include/lighting.glsl),
// written independently of the library's shaders. No GL here: lean_peer.cpp compiles and draws.
#pragma once

#include <fdphong/math.hpp>
#include <fdphong/scene_types.hpp>

#include <array>
#include <string>
#include <vector>

namespace fdphong::bench::lean {

/// What the shader knows about a light at compile time. "Attenuated": a linear or quadratic term;
/// a constant-only attenuation is a constant factor, folded into the colour when packing.
enum class LightKind { Directional, Point, PointAttenuated, Spot, SpotAttenuated };
constexpr int kLightKinds = 5;

/// The lights of one kind, in eye space, in the order of the view's list. Three floats per light
/// in each vector (cone: two), ready for glUniform3fv / glUniform2fv.
struct LightGroup {
  int count = 0;
  /// 1/k needs the library's k > 0 guard only if a coefficient is negative (k > 0 otherwise).
  bool guardAttenuation = false;
  std::vector<float> position;  ///< directional: the unit vector towards the light
  std::vector<float> colour;  ///< colour * intensity (* the constant attenuation factor)
  std::vector<float> direction;  ///< spot: unit, the way the light points
  std::vector<float> attenuation;  ///< attenuated: constant, linear, quadratic
  std::vector<float> cone;  ///< spot: smoothstep edges (cos outer, max(cos inner, cos outer + 1e-4))
};

struct LightSet {
  std::array<LightGroup, kLightKinds> groups;
};

/// Packs a view's lights: world -> eye by `view`, intensity into the colour, spot cone cosines,
/// grouped by kind. At most kMaxLights are used, as the library does.
LightSet packLights(const std::vector<Light>& lights, const Mat4& view);

struct Variant {
  bool perPixel = true;  ///< phong-lean: lighting per fragment; false: gouraud-lean, per vertex
  bool textured = false;  ///< the base-colour texture multiplies the diffuse part
  bool twoSided = false;  ///< the normal flips towards the eye
};

struct Sources {
  std::string vertex, fragment;
};

/// The two stages for `lights` (only the kinds and counts matter, not the values) and `variant`.
Sources generateSources(const LightSet& lights, const Variant& variant);

/// Uniform names of group `kind`'s arrays, e.g. "uPointPosition"; "" where the kind has no such array.
std::string uniformName(int kind, const char* field);

}  // namespace fdphong::bench::lean
