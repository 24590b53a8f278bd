// The embedding contract: fdphong restores every piece of GL state it changes, draws a host's own
// VAO with 8-, 16- and 32-bit indices as it draws its own Mesh, reports broken shaders by file and
// line, and refuses what it cannot draw with a clear error.
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "light_sets.hpp"
#include "host_vertex_arrays.hpp"

#include "gl/context_impl.hpp"
#include "gl/program.hpp"

#include <fdphong/metrics.hpp>

#include <filesystem>
#include <fstream>

namespace fdphong::testing {
namespace {

const gl::Functions& G() { return context().impl().gl; }

struct Sentinels {
  GLuint program = 0, vao = 0, array = 0, uniform = 0, uniformIndexed = 0, atomic = 0, texture = 0;
};

struct Snapshot {
  GLint program, vao, array, uniform, uniformIndexed, uniformStart, uniformSize, atomic, atomicIndexed, patch,
      polygon[2], depthFunc, active, texture, feedback;
  GLboolean depthMask, depthTest, cull, blend, discard;
  bool operator==(const Snapshot& o) const {
    return program == o.program && vao == o.vao && array == o.array && uniform == o.uniform &&
           uniformIndexed == o.uniformIndexed && uniformStart == o.uniformStart && uniformSize == o.uniformSize &&
           atomic == o.atomic && atomicIndexed == o.atomicIndexed && patch == o.patch && polygon[0] == o.polygon[0] &&
           depthFunc == o.depthFunc && active == o.active && texture == o.texture && feedback == o.feedback &&
           depthMask == o.depthMask && depthTest == o.depthTest && cull == o.cull && blend == o.blend &&
           discard == o.discard;
  }
};

Snapshot snapshot() {
  const gl::Functions& g = G();
  Snapshot s{};
  g.GetIntegerv(GL_CURRENT_PROGRAM, &s.program);
  g.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &s.vao);
  g.GetIntegerv(GL_ARRAY_BUFFER_BINDING, &s.array);
  g.GetIntegerv(GL_UNIFORM_BUFFER_BINDING, &s.uniform);
  g.GetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, 0, &s.uniformIndexed);
  g.GetIntegeri_v(GL_UNIFORM_BUFFER_START, 0, &s.uniformStart);
  g.GetIntegeri_v(GL_UNIFORM_BUFFER_SIZE, 0, &s.uniformSize);
  g.GetIntegerv(GL_ATOMIC_COUNTER_BUFFER_BINDING, &s.atomic);
  g.GetIntegeri_v(GL_ATOMIC_COUNTER_BUFFER_BINDING, 0, &s.atomicIndexed);
  g.GetIntegerv(GL_PATCH_VERTICES, &s.patch);
  g.GetIntegerv(GL_POLYGON_MODE, s.polygon);
  g.GetIntegerv(GL_DEPTH_FUNC, &s.depthFunc);
  g.GetIntegerv(GL_ACTIVE_TEXTURE, &s.active);
  g.ActiveTexture(GL_TEXTURE0);
  g.GetIntegerv(GL_TEXTURE_BINDING_2D, &s.texture);
  g.ActiveTexture(GLenum(s.active));
  g.GetIntegerv(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, &s.feedback);
  g.GetBooleanv(GL_DEPTH_WRITEMASK, &s.depthMask);
  s.depthTest = g.IsEnabled(GL_DEPTH_TEST);
  s.cull = g.IsEnabled(GL_CULL_FACE);
  s.blend = g.IsEnabled(GL_BLEND);
  s.discard = g.IsEnabled(GL_RASTERIZER_DISCARD);
  return s;
}

TEST(Embedding, EveryModeRestoresTheHostsState) {
  const gl::Functions& g = G();
  auto scene = io::builtinScene("sphere");
  ASSERT_TRUE(scene);
  auto mesh = Mesh::create(context(), scene->objects[0].mesh);
  ASSERT_TRUE(mesh) << mesh.error();
  auto target = OffscreenTarget::create(context(), 64, 64);
  ASSERT_TRUE(target);
  auto texture = Texture::create(context(), Image(4, 4));
  ASSERT_TRUE(texture);
  // The same mesh in the host's own VAOs, made before the sentinels are bound.
  const HostVertexArrays host = hostVertexArrays(scene->objects[0].mesh);

  // Sentinels: objects of the host's own, bound where fdphong will want to bind its own.
  gl::ShaderSources sources;
  sources.addFile("host.vert", "in vec3 p; void main() { gl_Position = vec4(p, 1.0); }\n");
  sources.addFile("host.frag", "out vec4 c; void main() { c = vec4(1.0); }\n");
  gl::ProgramDescription hostProgram;
  hostProgram.name = "host";
  hostProgram.stages = {{GL_VERTEX_SHADER, "host.vert"}, {GL_FRAGMENT_SHADER, "host.frag"}};
  auto program = gl::buildProgram(context().impl(), sources, hostProgram);
  ASSERT_TRUE(program) << program.error();
  gl::VertexArray vao = gl::VertexArray::create(g);
  gl::Buffer array = gl::Buffer::create(g), uniform = gl::Buffer::create(g), atomic = gl::Buffer::create(g);
  gl::Texture hostTexture = gl::Texture::create(g);
  target->bind();
  g.UseProgram(program->id());
  g.BindVertexArray(vao.id());
  g.BindBuffer(GL_ARRAY_BUFFER, array.id());
  g.BindBuffer(GL_UNIFORM_BUFFER, uniform.id());
  g.BufferData(GL_UNIFORM_BUFFER, 4096, nullptr, GL_STATIC_DRAW);
  g.BindBufferRange(GL_UNIFORM_BUFFER, 0, uniform.id(), 256, 1024);
  g.BindBuffer(GL_ATOMIC_COUNTER_BUFFER, atomic.id());
  g.BufferData(GL_ATOMIC_COUNTER_BUFFER, 64, nullptr, GL_STATIC_DRAW);
  g.BindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, atomic.id());
  g.PatchParameteri(GL_PATCH_VERTICES, 4);
  g.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  g.DepthFunc(GL_GREATER);
  g.DepthMask(GL_FALSE);
  g.Disable(GL_DEPTH_TEST);
  g.Enable(GL_CULL_FACE);
  g.Enable(GL_BLEND);
  g.ActiveTexture(GL_TEXTURE0);
  g.BindTexture(GL_TEXTURE_2D, hostTexture.id());
  g.ActiveTexture(GL_TEXTURE3);
  ASSERT_EQ(context().drainErrors(), "");
  const Snapshot before = snapshot();

  // Every specialised variant: each light set's shape (light_sets.hpp), textured and not.
  for (const NamedLights& set : testLightSets())
    for (bool textured : {true, false}) {
      Material material = scene->objects[0].material;
      material.baseColourTexture = textured ? texture->id() : 0;
      for (ShadingMode m : {ShadingMode::Phong, ShadingMode::Gouraud, ShadingMode::Subdivision, ShadingMode::Mixed,
                            ShadingMode::Quadratic}) {
        for (bool conventional : {false, true}) {
          if (m != ShadingMode::Subdivision && conventional) continue;
          Config c;
          c.mode = m;
          c.conventional = conventional;
          auto r = Renderer::create(context(), c);
          ASSERT_TRUE(r) << r.error();
          r->setCamera(orbitCamera(0, 0, 3, 64, 64));
          ASSERT_TRUE(r->setLights(set.lights));
          ASSERT_TRUE(r->setMaterial(material));
          ASSERT_TRUE(r->draw(*mesh)) << modeName(m);
          const std::string variant = std::string(modeName(m)) + (conventional ? " (conventional)" : "") + ", " +
                                      set.name + " lights" + (textured ? ", textured" : "");
          EXPECT_TRUE(snapshot() == before) << "state changed by " << variant;
          if (m == ShadingMode::Subdivision) {
            auto captured = r->capture(*mesh);
            ASSERT_TRUE(captured) << captured.error();
            EXPECT_TRUE(snapshot() == before) << "state changed by capture(), " << variant;
          }
          // The host's VAOs through drawVertexArray, every index size, every index.
          for (int indexSize : {1, 2, 4}) {
            Status drawn = r->drawVertexArray(host.vertexArray(indexSize), host.indexCount, indexSize);
            ASSERT_TRUE(drawn) << drawn.error();
            EXPECT_TRUE(snapshot() == before)
                << "state changed by drawVertexArray with " << indexSize << "-byte indices, " << variant;
          }
        }
      }
    }
  EXPECT_EQ(context().drainErrors(), "");
  EXPECT_EQ(context().debugErrorCount(), 0);
  g.UseProgram(0);
  g.BindVertexArray(0);
  g.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  g.DepthFunc(GL_LESS);
  g.DepthMask(GL_TRUE);
  g.Disable(GL_CULL_FACE);
  g.Disable(GL_BLEND);
  g.ActiveTexture(GL_TEXTURE0);
}

// A host's own VAO draws what fdphong's Mesh of the same data draws, whatever its index type: the
// same pixels, the same patch counts and draw calls, in every mode, and with one patch per draw
// call (each batch's offset into the element buffer is then counted in indices of that size).
// An index type read as another draws other triangles (or reads past the buffer): other pixels.
TEST(Embedding, HostVertexArraysOfEveryIndexSizeDrawAsTheMesh) {
  constexpr int kSize = 96;
  const Vec3 background{0.1f, 0.1f, 0.12f};
  auto scene = io::builtinScene("sphere");  // 153 vertices: 8-bit indices reach them all
  ASSERT_TRUE(scene) << scene.error();
  const MeshData& data = scene->objects[0].mesh;
  auto mesh = Mesh::create(context(), data);
  ASSERT_TRUE(mesh) << mesh.error();
  const HostVertexArrays host = hostVertexArrays(data);
  ASSERT_EQ(host.indexCount, mesh->indexCount());
  auto target = OffscreenTarget::create(context(), kSize, kSize);
  ASSERT_TRUE(target);
  // A texture of four colours, so texture coordinates read from the wrong vertex show too.
  Image texels(2, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      std::uint8_t* p = texels.at(x, y);
      p[0] = x ? 230 : 40;
      p[1] = y ? 200 : 60;
      p[2] = x == y ? 220 : 30;
      p[3] = 255;
    }
  auto texture = Texture::create(context(), texels);
  ASSERT_TRUE(texture) << texture.error();
  View view{orbitCamera(20, 15, 3.0f, kSize, kSize), testLights(2), scene->objects[0].material};
  view.material.baseColourTexture = texture->id();
  const int debugBefore = context().debugErrorCount();
  Config batched = subdivisionConfig(4);
  batched.batchTriangleBudget = 1;
  const std::vector<NamedConfig> modes = {{"phong", phongConfig()},
                                          {"gouraud", gouraudConfig()},
                                          {"subdiv 4", subdivisionConfig(4)},
                                          {"lattice 5", subdivisionConfig(5, TessellationPattern::Lattice)},
                                          {"conventional 4", conventionalConfig(4)},
                                          {"adaptive", adaptiveConfig()},
                                          {"subdiv 4, one patch per draw", batched}};
  for (const NamedConfig& m : modes) {
    SCOPED_TRACE(m.name);
    auto r = Renderer::create(context(), m.config);
    ASSERT_TRUE(r) << r.error();
    applyView(*r, view);
    const Frame reference = drawFrame(*r, *mesh, *target, background);
    ASSERT_TRUE(reference.status) << reference.status.error();
    // The sphere fills about a third of the image from this distance.
    ASSERT_GT(coveredPixels(reference.image), kSize * kSize / 8);
    ASSERT_GT(reference.stats.primitivesGenerated, 0u);
    if (m.config.batchTriangleBudget == 1) {
      EXPECT_EQ(reference.stats.drawRanges, host.indexCount / 3);
    }
    for (int indexSize : {1, 2, 4}) {
      SCOPED_TRACE(std::to_string(indexSize) + "-byte indices");
      const Frame frame =
          drawVertexArrayFrame(*r, host.vertexArray(indexSize), host.indexCount, indexSize, *target, background);
      ASSERT_TRUE(frame.status) << frame.status.error();
      EXPECT_GT(coveredPixels(frame.image), 0);
      EXPECT_TRUE(sameImage(frame.image, reference.image))
          << "the host VAO draws differently from the Mesh: max difference "
          << maxChannelDifference(frame.image, reference.image) << " in "
          << pixelsOverTolerance(frame.image, reference.image, 0) << " pixels";
      EXPECT_EQ(patchCounts(frame.stats), patchCounts(reference.stats));
      // A Mesh's patch draws are sized by its clusters' level bounds; a host's vertex array has no
      // clusters, so its draws assume every patch at the highest level: never fewer.
      EXPECT_GE(frame.stats.drawRanges, reference.stats.drawRanges);
    }
  }
  EXPECT_EQ(context().drainErrors(), "");
  EXPECT_EQ(context().debugErrorCount(), debugBefore);
}

// A setConfig that only moves the attribute locations links programs with the new ones: a mesh
// uploaded at the moved locations draws, on the same renderer, what a mesh at the default ones drew
// before, in every mode. A program kept from before the move would read positions from a location
// nothing feeds (a constant (0, 0, 0, 1)): no covered pixel.
TEST(Embedding, MovedAttributeLocationsRelinkEveryMode) {
  constexpr int kSize = 64;
  const Vec3 background{0.1f, 0.1f, 0.12f};
  auto scene = io::builtinScene("sphere");
  ASSERT_TRUE(scene) << scene.error();
  const MeshData& data = scene->objects[0].mesh;
  AttributeLocations moved;
  moved.position = 5;
  moved.normal = 6;
  moved.texCoord = 7;
  moved.plain = 4;
  auto atDefault = Mesh::create(context(), data);
  auto atMoved = Mesh::create(context(), data, moved);
  ASSERT_TRUE(atDefault) << atDefault.error();
  ASSERT_TRUE(atMoved) << atMoved.error();
  auto target = OffscreenTarget::create(context(), kSize, kSize);
  ASSERT_TRUE(target);
  View view{orbitCamera(20, 15, 3.0f, kSize, kSize), testLights(2), scene->objects[0].material};
  const std::vector<NamedConfig> modes = {{"phong", phongConfig()},
                                          {"gouraud", gouraudConfig()},
                                          {"subdiv 4", subdivisionConfig(4)},
                                          {"adaptive", adaptiveConfig()},
                                          {"mixed", mixedConfig()},
                                          {"quadratic", quadraticConfig()},
                                          {"conventional 4", conventionalConfig(4)}};
  for (const NamedConfig& m : modes) {
    SCOPED_TRACE(m.name);
    auto r = Renderer::create(context(), m.config);
    ASSERT_TRUE(r) << r.error();
    applyView(*r, view);
    const Frame before = drawFrame(*r, *atDefault, *target, background);
    ASSERT_TRUE(before.status) << before.status.error();
    ASSERT_GT(coveredPixels(before.image), kSize * kSize / 8);
    Config config = m.config;
    config.locations = moved;
    ASSERT_TRUE(r->setConfig(config));
    const Frame after = drawFrame(*r, *atMoved, *target, background);
    ASSERT_TRUE(after.status) << after.status.error();
    EXPECT_TRUE(sameImage(after.image, before.image))
        << "moved locations draw differently: " << coveredPixels(after.image) << " covered pixels against "
        << coveredPixels(before.image) << ", max difference " << maxChannelDifference(after.image, before.image);
  }
  EXPECT_EQ(context().drainErrors(), "");
}

// The error of Renderer::create for `config` with a shader directory (under the test output) whose
// only file is `file` with `text`; the embedded shaders fill in the rest. Fails the test when
// create() succeeds.
std::string errorWithShaderFile(Config config, const std::string& name, const std::string& file,
                                const std::string& text) {
  const std::string dir = outputDirectory() + "/" + name;
  std::filesystem::create_directories(dir + "/include");
  std::ofstream(dir + "/" + file) << text;
  config.shaderDirectory = dir;
  auto r = Renderer::create(context(), config);
  EXPECT_FALSE(r) << "a renderer was made from a broken " << file;
  return r ? std::string() : r.error();
}

TEST(Embedding, BrokenShaderReportsFileAndLine) {
  const std::string e = errorWithShaderFile(phongConfig(), "broken-stage", "phong.frag",
                                            "#include \"include/lighting.glsl\"\n"
                                            "#include \"include/output.glsl\"\n"
                                            "out vec4 fdphongColour;\n"
                                            "void main() {\n"
                                            "  fdphongColour = undeclaredThing;\n"
                                            "}\n");
  EXPECT_NE(e.find("shaders/phong.frag:5"), std::string::npos) << e;
  EXPECT_NE(e.find("undeclaredThing"), std::string::npos) << "the driver's log is kept: " << e;
}

TEST(Embedding, BrokenIncludeReportsTheIncludedFile) {
  const std::string e = errorWithShaderFile(gouraudConfig(), "broken-include", "include/output.glsl",
                                            "// line 1\n"
                                            "vec4 fdphongCombine(vec3 d, vec3 s, vec2 uv) {\n"
                                            "  return vec4(d + s, 1.0) +;\n"
                                            "}\n");
  EXPECT_NE(e.find("shaders/include/output.glsl:3"), std::string::npos) << e;
}

TEST(Embedding, MissingIncludeIsNamed) {
  const std::string e = errorWithShaderFile(phongConfig(), "missing-include", "phong.vert",
                                            "#include \"include/nope.glsl\"\nvoid main() {}\n");
  EXPECT_NE(e.find("shaders/include/nope.glsl: no such shader file"), std::string::npos) << e;
  EXPECT_NE(e.find("included from shaders/phong.vert:1"), std::string::npos) << e;
}

TEST(Embedding, BadInputIsRefusedWithAClearError) {
  Config c;
  for (int level : {0, 65, -3, 1000}) {
    c.level = level;
    auto r = Renderer::create(context(), c);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().find("level " + std::to_string(level) + " is out of range (1..64)"), std::string::npos)
        << r.error();
  }
  c.level = 4;
  auto r = Renderer::create(context(), c);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->drawVertexArray(1, 7));  // not a multiple of 3: triangles only
  EXPECT_FALSE(r->setLights(std::vector<Light>(17)));
  Material m;
  m.shininess = 0.5f;
  EXPECT_FALSE(r->setMaterial(m));
  m.shininess = 2000;
  EXPECT_FALSE(r->setMaterial(m));
  MeshData bad;
  bad.positions = {{0, 0, 0}, {1, 0, 0}, {0, std::nanf(""), 0}};
  bad.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  bad.indices = {0, 1, 2};
  auto mesh = Mesh::create(context(), bad);
  ASSERT_FALSE(mesh);
  EXPECT_NE(mesh.error().find("position 2 is not finite"), std::string::npos) << mesh.error();
  bad.positions[2] = {0, 1, 0};
  bad.indices = {0, 1, 3};
  mesh = Mesh::create(context(), bad);
  ASSERT_FALSE(mesh);
  EXPECT_NE(mesh.error().find("out of range"), std::string::npos) << mesh.error();
}

TEST(Embedding, TooOldContextIsNamed) {
  // A fake loader whose GL_VERSION is 3.3: Context::create must refuse, naming renderer and version.
  static auto fakeGetString = [](GLenum name) -> const GLubyte* {
    static const char* version = "3.3 (Core Profile) Fake";
    static const char* renderer = "fake renderer";
    return reinterpret_cast<const GLubyte*>(name == GL_VERSION ? version : renderer);
  };
  static PFNGLGETSTRINGPROC getString = [](GLenum name) { return fakeGetString(name); };
  auto old = Context::create([](const char* fn) -> ProcAddress {
    return std::string(fn) == "glGetString" ? reinterpret_cast<ProcAddress>(getString) : nullptr;
  });
  ASSERT_FALSE(old);
  EXPECT_NE(old.error().find("OpenGL 4.0"), std::string::npos) << old.error();
  EXPECT_NE(old.error().find("fake renderer"), std::string::npos) << old.error();
  EXPECT_NE(old.error().find("3.3 (Core Profile) Fake"), std::string::npos) << old.error();
  auto none = Context::create([](const char*) -> ProcAddress { return nullptr; });
  ASSERT_FALSE(none);
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
