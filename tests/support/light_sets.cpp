#include "light_sets.hpp"

#include "gl_fixture.hpp"

#include <algorithm>

namespace fdphong::testing {

std::vector<Light> oneOfEachShape() {
  std::vector<Light> lights(5);
  lights[0].type = LightType::Directional;
  lights[0].direction = normalize(Vec3{-0.4f, -0.5f, -1.0f});
  lights[0].colour = {0.3f, 0.33f, 0.36f};
  lights[1].position = {2.5f, 2.0f, 3.0f};
  lights[1].colour = {0.45f, 0.4f, 0.35f};
  lights[2].position = {-2.0f, 1.0f, 2.5f};
  lights[2].linearAttenuation = 0.15f;
  lights[2].quadraticAttenuation = 0.05f;
  lights[2].intensity = 1.2f;
  for (int i : {3, 4}) {
    Light& spot = lights[std::size_t(i)];
    spot.type = LightType::Spot;
    spot.position = i == 3 ? Vec3{0.5f, 3.0f, 2.5f} : Vec3{-1.5f, -2.0f, 3.0f};
    spot.direction = normalize(Vec3{0, 0, 0} - spot.position);
    spot.spotInnerDegrees = 12;
    spot.spotOuterDegrees = 24;
    spot.colour = {0.6f, 0.6f, 0.55f};
  }
  lights[4].constantAttenuation = 0.5f;
  lights[4].quadraticAttenuation = 0.08f;
  return lights;
}

std::vector<NamedLights> testLightSets() {
  std::vector<Light> shapes = oneOfEachShape();
  std::vector<Light> sixteen;
  for (int i = 0; i < kMaxLights; ++i) {
    Light l = shapes[std::size_t(i % 5)];
    l.intensity *= 0.2f;
    if (l.type != LightType::Directional) l.position = l.position + Vec3{0.3f * float(i % 3), 0.2f * float(i % 4), 0};
    sixteen.push_back(l);
  }
  std::vector<Light> mixed = {shapes[3], shapes[1], shapes[4], shapes[0], shapes[2]};
  return {{"none", {}}, {"one", testLights(1)}, {"eight", testLights(8)}, {"sixteen", sixteen}, {"mixed", mixed}};
}

}  // namespace fdphong::testing
