// The API's error paths, one table (issue 18, item 3). Every field of fdphong::Config with a range
// is tried at and just past each end of it; every rejecting call of the draw API (setLights,
// setMaterial, drawVertexArray) is tried with what it must refuse and with its valid extremes.
//
// A bad row must be refused with a message that names the field and the offending value, and the
// same message from Config::validate, Renderer::create and Renderer::setConfig; a refused call must
// leave the renderer as it was: config() unchanged, and the next draw bit-identical to the one
// before. draw() itself takes no configuration: the only configurations it can see are those
// create() and setConfig() accepted, so "draw refuses a bad config" is asserted as "after the
// refusal draw still draws the old one, exactly".
//
// A valid row must draw: no error, no GL error, no KHR_debug error, the same pixels whether the
// config came through create() or through setConfig() on a renderer that has drawn before, and
// where the field cannot change pixels (bindings, units, the batch budget) the same pixels and patch
// counts as the default config.
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "host_vertex_arrays.hpp"

#include "gl/context_impl.hpp"
#include "gl/handle.hpp"

#include <fdphong/metrics.hpp>

#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>

namespace fdphong::testing {
namespace {

constexpr int kSize = 48;
const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

const gl::Functions& G() { return context().impl().gl; }

GLint glInteger(GLenum name) {
  GLint value = 0;
  G().GetIntegerv(name, &value);
  return value;
}

// An octahedron with smooth normals and texture coordinates: 8 patches, a highlight, cheap at
// level 64 on llvmpipe.
MeshData octahedron() {
  MeshData m;
  m.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& p : m.positions) {
    m.normals.push_back(normalize(p));
    m.texCoords.push_back({0.5f + 0.45f * p.x + 0.2f * p.z, 0.5f + 0.45f * p.y - 0.2f * p.z});
  }
  m.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  return m;
}

Image checker() {
  Image image(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      std::uint8_t* p = image.at(x, y);
      bool odd = (x + y) % 2 != 0;
      p[0] = odd ? 250 : 40;
      p[1] = std::uint8_t(60 * x);
      p[2] = odd ? 30 : 220;
      p[3] = 255;
    }
  return image;
}

// Everything in a Config, as text (floats in hex, so NaN and -0 are told apart): config() must come
// back unchanged after a refused setConfig.
std::string describe(const Config& c) {
  std::ostringstream s;
  auto f = [](float v) {
    char text[64];
    std::snprintf(text, sizeof text, "%a", double(v));
    return std::string(text);
  };
  s << "mode " << int(c.mode) << " reflection " << int(c.reflection) << " srgb " << c.srgbOutput << " level " << c.level
    << " pattern " << int(c.pattern) << " dual " << c.dualSpace << " recovery " << c.recovery << " conventional "
    << c.conventional << " cull " << c.cullBackFaces << " clip " << c.clip << " htest " << c.hTest << " threshold "
    << f(c.hTestThreshold) << " adaptive " << c.adaptive << " target " << f(c.errorTarget) << " ppe "
    << f(c.pixelsPerEdge) << " maxLevel " << c.maxLevel << " wire " << c.wireframe << " budget "
    << c.batchTriangleBudget << " stats " << c.collectStats << " locations " << c.locations.position << ","
    << c.locations.normal << "," << c.locations.texCoord << " ubo " << c.uniformBinding << " atomic "
    << c.atomicCounterBinding << " unit " << c.textureUnit << " dir '" << c.shaderDirectory << "' defines";
  for (auto& d : c.extraDefines) s << " '" << d << "'";
  return s.str();
}

struct Scene {
  Mesh mesh;
  Texture texture;
  OffscreenTarget target;
  Camera camera;
  std::vector<Light> lights;
  Material material;
};

Scene* gScene = nullptr;
Scene& scene() { return *gScene; }

std::unique_ptr<Scene> makeScene() {
  auto mesh = Mesh::create(context(), octahedron());
  auto texture = Texture::create(context(), checker());
  auto target = OffscreenTarget::create(context(), kSize, kSize);
  if (!mesh || !texture || !target) {
    ADD_FAILURE() << "scene set-up failed: " << mesh.error() << texture.error() << target.error();
    return nullptr;
  }
  auto out =
      std::unique_ptr<Scene>(new Scene{std::move(mesh).value(), std::move(texture).value(), std::move(target).value(),
                                       orbitCamera(25, 20, 3.2f, kSize, kSize), testLights(2), Material{}});
  out->material.baseColourTexture = out->texture.id();
  out->material.shininess = 24;
  return out;
}

// The scene the rows draw, for the length of one test: made at its start and destroyed before the
// context (GL objects must not outlive it).
class SceneInUse {
 public:
  SceneInUse() : owned_(makeScene()) { gScene = owned_.get(); }
  ~SceneInUse() { gScene = nullptr; }
  explicit operator bool() const { return owned_ != nullptr; }

 private:
  std::unique_ptr<Scene> owned_;
};

const Vec3 kBackground{0.1f, 0.1f, 0.12f};

void prepare(Renderer& r) {
  r.setCamera(scene().camera);
  EXPECT_TRUE(r.setLights(scene().lights));
  EXPECT_TRUE(r.setMaterial(scene().material));
}

Frame drawScene(Renderer& r) { return drawFrame(r, scene().mesh, scene().target, kBackground); }

// The message names every one of `parts` (field and value).
::testing::AssertionResult names(const std::string& message, const std::vector<std::string>& parts) {
  for (const std::string& part : parts)
    if (message.find(part) == std::string::npos)
      return ::testing::AssertionFailure() << "the message \"" << message << "\" does not name \"" << part << "\"";
  return ::testing::AssertionSuccess();
}

// GL errors and KHR_debug errors since the last call, as text (empty: none).
struct GlErrorWatch {
  int debugBefore = context().debugErrorCount();
  std::size_t logBefore = gl().logErrors.size();
  std::string take() {
    std::string out = context().drainErrors();
    int debug = context().debugErrorCount() - debugBefore;
    if (debug) out += (out.empty() ? "" : "; ") + std::to_string(debug) + " KHR_debug error(s)";
    for (std::size_t i = logBefore; i < gl().logErrors.size(); ++i) out += "; log: " + gl().logErrors[i];
    debugBefore = context().debugErrorCount();
    logBefore = gl().logErrors.size();
    return out;
  }
};

struct ConfigRow {
  std::string name;
  std::function<void(Config&)> edit;
  std::vector<std::string> names;  ///< empty: the config is valid and must draw
  bool asDefault = false;  ///< valid, and must draw exactly what the default config draws
};

struct ApiRow {
  std::string name;
  std::function<Status(Renderer&)> call;
  std::vector<std::string> names;  ///< empty: the call must succeed
  bool drawsScene = false;  ///< the call draws the scene itself: compare its image with the default's
};

std::vector<ConfigRow> configRows() {
  const int maxTess = context().info().maxTessGenLevel;
  const std::string overTess = std::to_string(maxTess + 1);
  const GLint maxUbo = glInteger(GL_MAX_UNIFORM_BUFFER_BINDINGS);
  const GLint maxAtomic = glInteger(GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS);
  const GLint maxUnits = glInteger(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS);
  const GLint maxAttribs = glInteger(GL_MAX_VERTEX_ATTRIBS);
  std::printf(
      "limits: GL_MAX_TESS_GEN_LEVEL %d, GL_MAX_UNIFORM_BUFFER_BINDINGS %d, "
      "GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS %d, GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS %d, GL_MAX_VERTEX_ATTRIBS %d\n",
      maxTess, maxUbo, maxAtomic, maxUnits, maxAttribs);
  auto adaptive = [](std::function<void(Config&)> then) {
    return [then](Config& c) {
      c.adaptive = true;
      then(c);
    };
  };
  std::vector<ConfigRow> rows = {
      // level: 1 .. GL_MAX_TESS_GEN_LEVEL
      {"level 0", [](Config& c) { c.level = 0; }, {"level 0", "(1.."}},
      {"level 1", [](Config& c) { c.level = 1; }, {}},
      {"level max", [=](Config& c) { c.level = maxTess; }, {}},
      {"level max+1", [=](Config& c) { c.level = maxTess + 1; }, {"level " + overTess}},
      {"level -3", [](Config& c) { c.level = -3; }, {"level -3"}},
      {"level 1000", [](Config& c) { c.level = 1000; }, {"level 1000"}},
      {"lattice level max",
       [=](Config& c) {
         c.pattern = TessellationPattern::Lattice;
         c.level = maxTess;
       },
       {}},
      // maxLevel: 1 .. GL_MAX_TESS_GEN_LEVEL (checked whether or not adaptive is on)
      {"maxLevel 0", [](Config& c) { c.maxLevel = 0; }, {"max level 0"}},
      {"maxLevel -1", [](Config& c) { c.maxLevel = -1; }, {"max level -1"}},
      {"maxLevel 1 adaptive", adaptive([](Config& c) { c.maxLevel = 1; }), {}},
      {"maxLevel max adaptive", adaptive([=](Config& c) { c.maxLevel = maxTess; }), {}},
      {"maxLevel max+1", [=](Config& c) { c.maxLevel = maxTess + 1; }, {"max level " + overTess}},
      // errorTarget: (0, 255] in 1/255 units
      {"errorTarget 0", [](Config& c) { c.errorTarget = 0; }, {"error target 0"}},
      {"errorTarget -1", [](Config& c) { c.errorTarget = -1; }, {"error target -1"}},
      {"errorTarget NaN", [](Config& c) { c.errorTarget = kNaN; }, {"error target", "nan"}},
      {"errorTarget inf", [](Config& c) { c.errorTarget = kInf; }, {"error target", "inf"}},
      {"errorTarget 0.001 adaptive", adaptive([](Config& c) { c.errorTarget = 0.001f; }), {}},
      {"errorTarget 255 adaptive", adaptive([](Config& c) { c.errorTarget = 255; }), {}},
      {"errorTarget 256", [](Config& c) { c.errorTarget = 256; }, {"error target 256"}},
      // pixelsPerEdge: [0.5, 4096]
      {"pixelsPerEdge 0", [](Config& c) { c.pixelsPerEdge = 0; }, {"pixels per edge 0"}},
      {"pixelsPerEdge 0.49", [](Config& c) { c.pixelsPerEdge = 0.49f; }, {"pixels per edge 0.49"}},
      {"pixelsPerEdge -1", [](Config& c) { c.pixelsPerEdge = -1; }, {"pixels per edge -1"}},
      {"pixelsPerEdge NaN", [](Config& c) { c.pixelsPerEdge = kNaN; }, {"pixels per edge", "nan"}},
      {"pixelsPerEdge 0.5 adaptive", adaptive([](Config& c) { c.pixelsPerEdge = 0.5f; }), {}},
      {"pixelsPerEdge 4096 adaptive", adaptive([](Config& c) { c.pixelsPerEdge = 4096; }), {}},
      {"pixelsPerEdge 4096.5", [](Config& c) { c.pixelsPerEdge = 4096.5f; }, {"pixels per edge 4096.5"}},
      // hTestThreshold: [0, 1)
      {"hTestThreshold 0", [](Config& c) { c.hTestThreshold = 0; }, {}},
      {"hTestThreshold 0.999", [](Config& c) { c.hTestThreshold = 0.999f; }, {}},
      {"hTestThreshold -0.01", [](Config& c) { c.hTestThreshold = -0.01f; }, {"H-test threshold -0.01"}},
      {"hTestThreshold 1", [](Config& c) { c.hTestThreshold = 1; }, {"H-test threshold 1"}},
      {"hTestThreshold NaN", [](Config& c) { c.hTestThreshold = kNaN; }, {"H-test threshold", "nan"}},
      // adaptive needs the native pattern
      {"adaptive lattice",
       [](Config& c) {
         c.adaptive = true;
         c.pattern = TessellationPattern::Lattice;
       },
       {"adaptive", "lattice"}},
      {"adaptive native", [](Config& c) { c.adaptive = true; }, {}},
      {"lattice uniform", [](Config& c) { c.pattern = TessellationPattern::Lattice; }, {}},
      // batchTriangleBudget: >= 0, 0 = automatic; batching must not change a pixel
      {"batchTriangleBudget -1", [](Config& c) { c.batchTriangleBudget = -1; }, {"batch triangle budget -1"}},
      {"batchTriangleBudget INT_MIN",
       [](Config& c) { c.batchTriangleBudget = INT_MIN; },
       {"batch triangle budget " + std::to_string(INT_MIN)}},
      {"batchTriangleBudget 1", [](Config& c) { c.batchTriangleBudget = 1; }, {}, true},
      {"batchTriangleBudget INT_MAX", [](Config& c) { c.batchTriangleBudget = INT_MAX; }, {}, true},
      // bindings and units: below the context's limits they must work (same pixels, same counts),
      // at the limit they must be refused before any GL call fails
      {"uniformBinding max-1", [=](Config& c) { c.uniformBinding = std::uint32_t(maxUbo - 1); }, {}, true},
      {"uniformBinding max",
       [=](Config& c) { c.uniformBinding = std::uint32_t(maxUbo); },
       {"uniform binding " + std::to_string(maxUbo)}},
      {"uniformBinding 1001", [](Config& c) { c.uniformBinding = 1001; }, {"uniform binding 1001"}},
      {"uniformBinding UINT32_MAX", [](Config& c) { c.uniformBinding = 0xffffffffu; }, {"uniform binding 4294967295"}},
      {"atomicCounterBinding 1", [](Config& c) { c.atomicCounterBinding = 1; }, {}, true},
      {"atomicCounterBinding max-1",
       [=](Config& c) { c.atomicCounterBinding = std::uint32_t(maxAtomic - 1); },
       {},
       true},
      {"atomicCounterBinding max",
       [=](Config& c) { c.atomicCounterBinding = std::uint32_t(maxAtomic); },
       {"atomic counter binding " + std::to_string(maxAtomic)}},
      {"textureUnit 5", [](Config& c) { c.textureUnit = 5; }, {}, true},
      {"textureUnit max-1", [=](Config& c) { c.textureUnit = std::uint32_t(maxUnits - 1); }, {}, true},
      {"textureUnit max",
       [=](Config& c) { c.textureUnit = std::uint32_t(maxUnits); },
       {"texture unit " + std::to_string(maxUnits)}},
      {"position location max",
       [=](Config& c) { c.locations.position = std::uint32_t(maxAttribs); },
       {"position", std::to_string(maxAttribs)}},
      {"normal location max",
       [=](Config& c) { c.locations.normal = std::uint32_t(maxAttribs); },
       {"normal", std::to_string(maxAttribs)}},
      {"texCoord at the plain flag's location",
       [](Config& c) { c.locations.texCoord = c.locations.plain; },
       {"texture coordinate and plain-flag locations are both 3"}},
      {"plain flag moved to 7", [](Config& c) { c.locations.plain = 7; }, {}, true},
  };
  return rows;
}

std::vector<ApiRow> apiRows(const HostVertexArrays& host) {
  auto lights = [](std::function<void(std::vector<Light>&)> edit) {
    return [edit](Renderer& r) {
      std::vector<Light> l = testLights(3);
      edit(l);
      return r.setLights(l);
    };
  };
  auto material = [](std::function<void(Material&)> edit) {
    return [edit](Renderer& r) {
      Material m = scene().material;
      edit(m);
      return r.setMaterial(m);
    };
  };
  auto drawArray = [](std::uint32_t vao, std::uint32_t count, int size) {
    return [=](Renderer& r) { return r.drawVertexArray(vao, count, size); };
  };
  auto drawBatched = [](std::uint32_t vao, std::uint32_t count, int size) {
    return [=](Renderer& r) {
      Config c = r.config();
      c.batchTriangleBudget = 1;
      if (Status s = r.setConfig(c); !s) return s;
      Status drawn = r.drawVertexArray(vao, count, size);
      if (drawn && (r.stats().drawRanges != count / 3 || r.stats().drawCalls != 1))
        return Status(Error{"expected " + std::to_string(count / 3) + " ranges in one draw call, made " +
                            std::to_string(r.stats().drawRanges) + " in " + std::to_string(r.stats().drawCalls)});
      return drawn;
    };
  };
  const std::uint32_t n = host.indexCount;
  return {
      // setLights: at most kMaxLights, finite, a direction for directional and spot lights
      {"17 lights", [](Renderer& r) { return r.setLights(std::vector<Light>(kMaxLights + 1)); }, {"17 lights", "16"}},
      {"16 lights", [](Renderer& r) { return r.setLights(testLights(kMaxLights)); }, {}},
      {"no lights", [](Renderer& r) { return r.setLights({}); }, {}},
      {"light 2 position NaN",
       lights([](std::vector<Light>& l) { l[2].position.y = kNaN; }),
       {"light 2", "position", "nan"}},
      {"light 0 intensity inf",
       lights([](std::vector<Light>& l) { l[0].intensity = kInf; }),
       {"light 0", "intensity", "inf"}},
      {"light 1 colour NaN", lights([](std::vector<Light>& l) { l[1].colour.z = kNaN; }), {"light 1", "colour", "nan"}},
      {"light 0 directional zero direction",
       lights([](std::vector<Light>& l) {
         l[0].type = LightType::Directional;
         l[0].direction = {0, 0, 0};
       }),
       {"light 0", "zero direction"}},
      {"light 1 spot zero direction",
       lights([](std::vector<Light>& l) {
         l[1].type = LightType::Spot;
         l[1].direction = {0, 0, 0};
       }),
       {"light 1", "zero direction"}},
      {"point light zero direction",
       lights([](std::vector<Light>& l) {
         l[2].direction = {0, 0, 0};
       }),
       {}},
      // setMaterial: shininess 1..1024, finite colours
      {"shininess 0", material([](Material& m) { m.shininess = 0; }), {"shininess 0", "1..1024"}},
      {"shininess 0.5", material([](Material& m) { m.shininess = 0.5f; }), {"shininess 0.5"}},
      {"shininess 1", material([](Material& m) { m.shininess = 1; }), {}},
      {"shininess 1024", material([](Material& m) { m.shininess = 1024; }), {}},
      {"shininess 1024.5", material([](Material& m) { m.shininess = 1024.5f; }), {"shininess 1024.5"}},
      {"shininess 2000", material([](Material& m) { m.shininess = 2000; }), {"shininess 2000"}},
      {"shininess NaN", material([](Material& m) { m.shininess = kNaN; }), {"shininess", "nan"}},
      {"diffuse NaN", material([](Material& m) { m.diffuse.y = kNaN; }), {"diffuse", "nan"}},
      {"specular inf", material([](Material& m) { m.specular.x = kInf; }), {"specular", "inf"}},
      {"ambient -inf", material([](Material& m) { m.ambient.z = -kInf; }), {"ambient", "-inf"}},
      // drawVertexArray: index sizes 1, 2, 4; whole triangles; a real VAO
      {"index size 3", drawArray(host.vao32.id(), n, 3), {"index size 3"}},
      {"index size 0", drawArray(host.vao32.id(), n, 0), {"index size 0"}},
      {"index size 8", drawArray(host.vao32.id(), n, 8), {"index size 8"}},
      {"index size -4", drawArray(host.vao32.id(), n, -4), {"index size -4"}},
      {"index count 7", drawArray(host.vao32.id(), 7, 4), {"index count 7"}},
      {"index count n-1", drawArray(host.vao32.id(), n - 1, 4), {"index count " + std::to_string(n - 1)}},
      {"vertex array 0", drawArray(0, n, 4), {"vertex array 0"}},
      {"index size 1", drawArray(host.vao8.id(), n, 1), {}, true},
      {"index size 2", drawArray(host.vao16.id(), n, 2), {}, true},
      {"index size 4", drawArray(host.vao32.id(), n, 4), {}, true},
      // one patch per draw call: the offset of every batch after the first scales with the index size
      {"index size 1, one patch per draw", drawBatched(host.vao8.id(), n, 1), {}, true},
      {"index size 2, one patch per draw", drawBatched(host.vao16.id(), n, 2), {}, true},
      {"index size 4, one patch per draw", drawBatched(host.vao32.id(), n, 4), {}, true},
  };
}

TEST(ApiErrors, EveryFieldAndErrorPath) {
  auto started = std::chrono::steady_clock::now();
  const ContextInfo& info = context().info();
  SceneInUse inUse;
  ASSERT_TRUE(inUse);
  GlErrorWatch watch;
  watch.take();

  // The default config's image and patch counts: what every refused call must leave behind.
  auto base = Renderer::create(context(), Config{});
  ASSERT_TRUE(base) << base.error();
  prepare(*base);
  Frame reference = drawScene(*base);
  ASSERT_TRUE(reference.status) << reference.status.error();
  ASSERT_GT(coveredPixels(reference.image), kSize * kSize / 8) << "the scene must cover part of the image";
  const PatchCounts referenceCounts = patchCounts(base->stats());
  ASSERT_GT(referenceCounts.subdivided, 0u);
  ASSERT_EQ(watch.take(), "");
  const std::string defaultDescription = describe(Config{});

  for (const ConfigRow& row : configRows()) {
    SCOPED_TRACE("config row \"" + row.name + "\"");
    Config bad;
    row.edit(bad);
    Status validated = bad.validate(info);

    // setConfig on a renderer that has drawn the default config (its programs are cached).
    auto existing = Renderer::create(context(), Config{});
    ASSERT_TRUE(existing) << existing.error();
    prepare(*existing);
    ASSERT_TRUE(drawScene(*existing).status);
    Status set = existing->setConfig(bad);

    if (!row.names.empty()) {
      auto created = Renderer::create(context(), bad);
      if (validated || created || set) {
        // Accepted: say where the bad value surfaces instead (a GL error at draw time, if at all).
        std::string consequence = "setConfig refused it";
        if (set) {
          Frame drawn = drawScene(*existing);
          consequence = drawn.status ? "the draw after setConfig succeeded"
                                     : "the draw after setConfig failed: " + drawn.status.error();
          std::string errors = watch.take();
          if (!errors.empty()) consequence += "; GL: " + errors;
        }
        auto verdict = [](bool ok, const std::string& error) {
          return ok ? std::string("accepted") : "refused (" + error + ")";
        };
        ADD_FAILURE() << "a bad config got past Config::validate or disagreeing checks: validate "
                      << verdict(bool(validated), validated.error()) << ", create "
                      << verdict(bool(created), created.error()) << ", setConfig " << verdict(bool(set), set.error())
                      << "; " << consequence;
      } else {
        EXPECT_TRUE(names(validated.error(), row.names));
        EXPECT_EQ(created.error(), validated.error()) << "create and validate disagree";
        EXPECT_EQ(set.error(), validated.error()) << "setConfig and validate disagree";
        EXPECT_EQ(describe(existing->config()), defaultDescription) << "a refused setConfig changed config()";
        Frame after = drawScene(*existing);
        EXPECT_TRUE(after.status) << after.status.error();
        EXPECT_TRUE(sameImage(after.image, reference.image))
            << "the draw after a refused setConfig differs from before";
        EXPECT_EQ(watch.take(), "");
      }
    } else {
      EXPECT_TRUE(validated) << validated.error();
      auto created = Renderer::create(context(), bad);
      ASSERT_TRUE(created) << created.error();
      prepare(*created);
      Frame fresh = drawScene(*created);
      EXPECT_TRUE(fresh.status) << fresh.status.error();
      PatchCounts freshCounts = patchCounts(created->stats());
      EXPECT_GT(coveredPixels(fresh.image), kSize * kSize / 8) << "a valid config must draw the scene";
      EXPECT_EQ(watch.take(), "") << "through create()";
      EXPECT_TRUE(set) << set.error();
      EXPECT_EQ(describe(existing->config()), describe(bad));
      Frame switched = drawScene(*existing);
      EXPECT_TRUE(switched.status) << switched.status.error();
      PatchCounts switchedCounts = patchCounts(existing->stats());
      EXPECT_EQ(watch.take(), "") << "through setConfig()";
      EXPECT_TRUE(sameImage(fresh.image, switched.image))
          << "create() and setConfig() draw the same config differently: max difference "
          << maxChannelDifference(fresh.image, switched.image);
      EXPECT_EQ(freshCounts, switchedCounts) << "create() and setConfig() count differently";
      if (row.asDefault) {
        EXPECT_TRUE(sameImage(fresh.image, reference.image)) << "the field must not change a pixel: max difference "
                                                             << maxChannelDifference(fresh.image, reference.image);
        EXPECT_EQ(freshCounts, referenceCounts) << "the field must not change the patch counts";
        EXPECT_TRUE(sameImage(switched.image, reference.image))
            << "through setConfig(): max difference " << maxChannelDifference(switched.image, reference.image);
        EXPECT_EQ(switchedCounts, referenceCounts) << "through setConfig()";
      }
    }
    watch.take();
    std::printf("config row %-32s %s\n", row.name.c_str(),
                !row.names.empty() ? (validated ? "accepted" : validated.error().c_str()) : "valid");
  }

  HostVertexArrays host = hostVertexArrays(octahedron());
  ASSERT_EQ(watch.take(), "");
  for (const ApiRow& row : apiRows(host)) {
    SCOPED_TRACE("API row \"" + row.name + "\"");
    auto r = Renderer::create(context(), Config{});
    ASSERT_TRUE(r) << r.error();
    prepare(*r);
    Frame before = drawScene(*r);
    ASSERT_TRUE(sameImage(before.image, reference.image));
    const std::string configBefore = describe(r->config());
    scene().target.clear(kBackground, 0.0f);
    const Image cleared = scene().target.read();
    Status s = row.call(*r);
    const Image afterCall = scene().target.read();
    if (!row.names.empty()) {
      EXPECT_FALSE(s) << "accepted";
      EXPECT_TRUE(names(s.error(), row.names));
      EXPECT_TRUE(sameImage(afterCall, cleared)) << "a refused call drew something";
      EXPECT_EQ(describe(r->config()), configBefore);
      Frame after = drawScene(*r);
      EXPECT_TRUE(after.status) << after.status.error();
      EXPECT_TRUE(sameImage(after.image, reference.image))
          << "a refused call changed what the renderer draws: max difference "
          << maxChannelDifference(after.image, reference.image);
    } else {
      EXPECT_TRUE(s) << s.error();
      if (row.drawsScene) {
        EXPECT_TRUE(sameImage(afterCall, reference.image))
            << "the host VAO draws differently from the Mesh: max difference "
            << maxChannelDifference(afterCall, reference.image);
      }
      Frame after = drawScene(*r);
      EXPECT_TRUE(after.status) << after.status.error();
      EXPECT_GT(coveredPixels(after.image), kSize * kSize / 8);
    }
    EXPECT_EQ(watch.take(), "");
    std::printf("API row    %-32s %s\n", row.name.c_str(),
                !row.names.empty() ? (s ? "accepted" : s.error().c_str()) : (s ? "ok" : s.error().c_str()));
  }
  // An index count of 0 is an empty draw, not an error, and touches no pixel.
  {
    scene().target.clear(kBackground, 0.0f);
    const Image cleared = scene().target.read();
    Status s = base->drawVertexArray(host.vao32.id(), 0, 4);
    EXPECT_TRUE(s) << s.error();
    EXPECT_TRUE(sameImage(scene().target.read(), cleared));
  }
  EXPECT_EQ(watch.take(), "");
  std::printf("api_errors: %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
}

// drawVertexArray takes the indices "from its element buffer": a VAO without one, or an index
// count past its end, must be refused with an error naming the VAO, not handed to the driver
// (Mesa reads the indices from client address 0 or past the buffer). Each case runs in a child
// process (a death test, re-executed with the same --backend), so a crash fails this test only.
TEST(ApiErrors, HostVertexArrayWithoutEnoughIndicesIsRefused) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  SceneInUse inUse;
  ASSERT_TRUE(inUse);
  HostVertexArrays host = hostVertexArrays(octahedron());
  gl::VertexArray noElements = vertexArrayWithoutElements(host);
  scene().target.bind();  // draws need a complete framebuffer (the headless default one is not)
  ASSERT_EQ(context().drainErrors(), "");
  struct Case {
    const char* name;
    GLuint vao;
    std::uint32_t count;
    std::vector<std::string> names;
  };
  const std::string noElementsName = "vertex array " + std::to_string(noElements.id());
  const std::string hostName = "vertex array " + std::to_string(host.vao32.id());
  const Case cases[] = {
      {"a VAO without an element buffer", noElements.id(), 3, {noElementsName, "element buffer"}},
      {"an index count past the element buffer", host.vao32.id(), 3000, {hostName, "3000", "element buffer"}},
  };
  for (ShadingMode mode : {ShadingMode::Subdivision, ShadingMode::Phong}) {
    Config c;
    c.mode = mode;
    auto r = Renderer::create(context(), c);
    ASSERT_TRUE(r) << r.error();
    prepare(*r);
    for (const Case& k : cases) {
      SCOPED_TRACE(std::string(k.name) + ", " + modeName(mode));
      EXPECT_EXIT(
          {
            Status s = r->drawVertexArray(k.vao, k.count, 4);
            std::string error = s.ok() ? "(no error)" : s.error();
            std::fprintf(stderr, "drawVertexArray returned: %s\n", error.c_str());
            std::_Exit(!s.ok() && names(error, k.names) ? 0 : 3);
          },
          ::testing::ExitedWithCode(0), "drawVertexArray returned")
          << "expected an error naming:" << ::testing::PrintToString(k.names);
    }
  }
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
