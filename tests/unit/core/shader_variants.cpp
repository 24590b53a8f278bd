// Writes every shader variant fdphong can assemble (stage files with #version, defines and
// expanded #includes) into a directory, so glslangValidator can check each stage offline, with no
// GL context. Usage: fdphong_shader_variants OUTDIR
#include "gl/program.hpp"
#include "shading/program_cache.hpp"
#include "shading/shader_interface.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace fdphong;

namespace {

const char* extension(GLenum stage) {
  switch (stage) {
    case GL_VERTEX_SHADER: return "vert";
    case GL_TESS_CONTROL_SHADER: return "tesc";
    case GL_TESS_EVALUATION_SHADER: return "tese";
    default: return "frag";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
    return 2;
  }
  std::filesystem::create_directories(argv[1]);
  gl::ShaderSources sources;
  struct Variant {
    std::string name;
    std::vector<gl::StageSource> stages;
    std::vector<std::string> defines;
    int version;
  };
  const std::vector<gl::StageSource> subdivision = {{GL_VERTEX_SHADER, "subdivision.vert"},
                                                    {GL_TESS_CONTROL_SHADER, "subdivision.tesc"},
                                                    {GL_TESS_EVALUATION_SHADER, "subdivision.tese"},
                                                    {GL_FRAGMENT_SHADER, "colour.frag"}};
  const std::vector<gl::StageSource> conventional = {{GL_VERTEX_SHADER, "conventional.vert"},
                                                     {GL_TESS_CONTROL_SHADER, "conventional.tesc"},
                                                     {GL_TESS_EVALUATION_SHADER, "conventional.tese"},
                                                     {GL_FRAGMENT_SHADER, "colour.frag"}};
  std::vector<Variant> variants = {
      {"phong", {{GL_VERTEX_SHADER, "phong.vert"}, {GL_FRAGMENT_SHADER, "phong.frag"}}, {}, 400},
      {"gouraud", {{GL_VERTEX_SHADER, "gouraud.vert"}, {GL_FRAGMENT_SHADER, "colour.frag"}}, {}, 400},
      {"phong-marked", {{GL_VERTEX_SHADER, "phong.vert"}, {GL_FRAGMENT_SHADER, "phong.frag"}}, {"FDPHONG_MARK_NONFINITE"}, 400},
      {"conventional", conventional, {}, 400},
      {"conventional-capture", conventional, {"FDPHONG_CAPTURE"}, 400},
      {"conventional-test-build", conventional, {"FDPHONG_PARITY_OFFSET 3", "FDPHONG_MARK_NONFINITE"}, 400},
  };
  // Every combination of the subdivision switches (the control and evaluation stages are the
  // ones the switches change; the vertex and fragment stages are validated with the first 64).
  const std::vector<gl::StageSource> tessellation = {subdivision[1], subdivision[2]};
  for (int bits = 0; bits < 256; ++bits) {
    if ((bits & 128) != 0 && (bits & 1) != 0) continue;  // adaptive + lattice is refused by Config
    std::vector<std::string> d;
    std::string name = "subdivision";
    auto flag = [&](int bit, const char* define, const char* tag) {
      if (bits & (1 << bit)) {
        d.push_back(define);
        name += std::string("-") + tag;
      }
    };
    flag(0, "FDPHONG_PATTERN_LATTICE", "lattice");
    flag(1, "FDPHONG_RECOVERY", "recovery");
    flag(2, "FDPHONG_DUAL_SPACE", "dual");
    flag(3, "FDPHONG_CULL", "cull");
    flag(4, "FDPHONG_CLIP", "clip");
    flag(5, "FDPHONG_STATS", "stats");
    flag(6, "FDPHONG_HTEST", "htest");
    flag(7, "FDPHONG_ADAPTIVE", "adaptive");
    variants.push_back({name, bits < 64 ? subdivision : tessellation, d, (bits & 32) ? 420 : 400});
  }
  variants.push_back({"subdivision-test-build", subdivision,
                      {"FDPHONG_RECOVERY", "FDPHONG_DUAL_SPACE", "FDPHONG_CULL", "FDPHONG_CLIP", "FDPHONG_CAPTURE",
                       "FDPHONG_PARITY_OFFSET 3", "FDPHONG_MARK_NONFINITE"},
                      400});
  // Specialised programs (Config::specialise): each mode with light sets of every shape and the
  // flags at both values, as describeVariant emits them.
  std::vector<Light> shapes(5);
  shapes[0].type = LightType::Directional;
  shapes[2].linearAttenuation = 0.1f;
  shapes[3].type = shapes[4].type = LightType::Spot;
  shapes[4].quadraticAttenuation = 0.1f;
  std::vector<Light> sixteen;
  for (int i = 0; i < kMaxLights; ++i) sixteen.push_back(shapes[std::size_t(i % 5)]);
  const std::vector<std::pair<std::string, std::vector<Light>>> lightSets = {
      {"0", {}}, {"1", {shapes[1]}}, {"5", shapes}, {"16", sixteen}};
  const std::vector<std::pair<std::string, std::vector<gl::StageSource>>> programs = {
      {"phong", variants[0].stages}, {"gouraud", variants[1].stages}, {"subdivision", subdivision},
      {"conventional", conventional}};
  for (const auto& [setName, lights] : lightSets)
    for (int flags = 0; flags < 2; ++flags)
      for (const auto& [programName, stages] : programs) {
        Config config;
        config.reflection = flags ? ReflectionModel::BlinnPhong : ReflectionModel::Phong;
        config.srgbOutput = flags != 0;
        Material material;
        material.twoSided = flags != 0;
        material.baseColourTexture = flags ? 1u : 0u;
        std::vector<std::string> d = shading::specialisationDefines(config, material, lights);
        if (programName == "subdivision") d.insert(d.end(), {"FDPHONG_RECOVERY", "FDPHONG_CULL", "FDPHONG_HTEST"});
        variants.push_back({programName + "-lights-" + setName + (flags ? "-flags" : ""), stages, d, 400});
      }
  int files = 0;
  for (const Variant& v : variants) {
    gl::ProgramDescription description;
    description.name = v.name;
    description.stages = v.stages;
    description.defines = shading::interfaceDefines();  // as the renderer's program assembly emits them
    description.defines.insert(description.defines.end(), v.defines.begin(), v.defines.end());
    description.glslVersion = v.version;
    for (const gl::StageSource& stage : v.stages) {
      auto assembled = gl::assembleStage(sources, description, stage);
      if (!assembled) {
        std::fprintf(stderr, "%s: %s\n", v.name.c_str(), assembled.error().c_str());
        return 1;
      }
      std::ofstream(std::string(argv[1]) + "/" + v.name + "." + extension(stage.stage)) << assembled->text;
      ++files;
    }
  }
  std::printf("%d stage files of %zu variants written to %s\n", files, variants.size(), argv[1]);
  return 0;
}
