// The light sets every specialised variant is tested with: each one a different shape of light set
// (count, types, attenuation), so each selects its own program (Config::specialise).
#pragma once

#include <fdphong/scene_types.hpp>

#include <string>
#include <vector>

namespace fdphong::testing {

struct NamedLights {
  std::string name;
  std::vector<Light> lights;
};

/// One light of each of the five shapes a specialised program tells apart: directional, point,
/// point with attenuation, spot, spot with attenuation; around a unit-sized model at the origin,
/// every one of them lighting its front (seen from +z).
std::vector<Light> oneOfEachShape();

/// none (0 lights), one (1 point), eight (8 points), sixteen (16: the five shapes in turn) and
/// mixed (oneOfEachShape, in a shuffled order).
std::vector<NamedLights> testLightSets();

}  // namespace fdphong::testing
