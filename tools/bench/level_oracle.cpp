#include "level_oracle.hpp"

#include "epoxy_program.hpp"
#include "scene_view.hpp"

#include "shading/creases.hpp"
#include "shading/frame_block.hpp"
#include "shading/patch_levels.hpp"

#include <fdphong/metrics.hpp>

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

namespace fdphong::bench {
namespace {

const Vec3 kBackground{0.1f, 0.1f, 0.12f};

// A patch by its corners as the element buffer holds them, rotated to start at the smallest (the
// cluster tier may reorder triangles, never their winding).
using Corners = std::array<std::uint32_t, 3>;
Corners canonical(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

// The lower convex hull of a patch's (triangles, error) over the levels, as the steps from level 1.
void hullSegments(const PatchErrors& e, std::vector<OracleCurve::Segment>& out) {
  std::vector<int> hull{1};
  for (int n = 2; n <= kOracleTop; ++n) {
    if (!(e[std::size_t(n)] < e[std::size_t(hull.back())])) continue;  // no better than a lower level
    while (hull.size() >= 2) {
      const int a = hull[hull.size() - 2], b = hull.back();
      const double ta = nativeTriangles(a), tb = nativeTriangles(b), tn = nativeTriangles(n);
      // b above the line from a to n: not on the lower hull
      if ((e[std::size_t(b)] - e[std::size_t(a)]) * (tn - ta) >= (e[std::size_t(n)] - e[std::size_t(a)]) * (tb - ta))
        hull.pop_back();
      else
        break;
    }
    hull.push_back(n);
  }
  for (std::size_t i = 1; i < hull.size(); ++i)
    out.push_back({nativeTriangles(hull[i]) - nativeTriangles(hull[i - 1]),
                   e[std::size_t(hull[i - 1])] - e[std::size_t(hull[i])]});
}

// The level of a patch's hull the oracle takes at `price` (error removed per triangle).
int oracleLevel(const PatchErrors& e, double price) {
  std::vector<OracleCurve::Segment> segments;
  hullSegments(e, segments);
  double triangles = 1;
  for (const OracleCurve::Segment& s : segments) {
    if (s.removed < price * s.triangles) break;
    triangles += s.triangles;
  }
  int level = 1;
  while (level < kOracleTop && nativeTriangles(level) < triangles - 0.5) ++level;
  return level;
}

double psnrOf(double squaredError, double pixels) {
  if (!(pixels > 0)) return 0;
  const double mse = squaredError / pixels;
  return mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
}

Material materialFor(const tools::GpuScene& gpu, std::size_t o, float shininess) {
  Material m = gpu.materials[o];
  if (shininess > 0) m.shininess = shininess;
  return m;
}

// Which patch each pixel of the frame shows: the bench's own draw (through libepoxy, as the lean
// peers), depth-tested and culled as the library's Phong draws, each fragment writing its object
// (alpha, from 1) and its primitive (the uploaded index buffer's triangle, 24 bits of RGB): exact
// in RGBA8. Per object and uploaded triangle, its pixels; empty where it cannot be drawn (no
// libepoxy context, more objects than alpha holds).
struct Visibility {
  std::vector<std::vector<std::uint32_t>> pixels;  // [object][uploaded triangle]
  std::vector<std::vector<std::uint32_t>> indices;  // [object]: the uploaded index buffer
  std::string missing;  // why there is none
};

Visibility visiblePixels(const tools::GpuScene& gpu, const Camera& camera, OffscreenTarget& target) {
  Visibility v;
  if (gpu.meshes.size() > 254) {
    v.missing = std::to_string(gpu.meshes.size()) + " objects (at most 254)";
    return v;
  }
  if (epoxy_gl_version() < 33) {
    v.missing = "no libepoxy GL context (EGL only)";
    return v;
  }
  static const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 uModelView, uProjection;
void main() { gl_Position = uProjection * (uModelView * vec4(position, 1.0)); }
)";
  static const char* kFragment = R"(#version 330 core
uniform uint uObject;
out vec4 colour;
void main() {
  uint id = uint(gl_PrimitiveID);
  colour = vec4(float(id & 255u), float((id >> 8) & 255u), float((id >> 16) & 255u), float(uObject)) / 255.0;
}
)";
  Result<std::uint32_t> program = buildEpoxyProgram("the level oracle's patch ids", kVertex, kFragment);
  if (!program) {
    v.missing = program.error();
    return v;
  }
  target.clear({0, 0, 0}, 0.0f);
  glUseProgram(*program);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glCullFace(GL_BACK);
  const auto toFloat = [](const Mat4& m) {
    std::array<float, 16> out{};
    for (int i = 0; i < 16; ++i) out[std::size_t(i)] = float(m.m[i]);
    return out;
  };
  glUniformMatrix4fv(glGetUniformLocation(*program, "uProjection"), 1, GL_FALSE, toFloat(camera.projection).data());
  const GLint modelView = glGetUniformLocation(*program, "uModelView");
  const GLint object = glGetUniformLocation(*program, "uObject");
  v.indices.resize(gpu.meshes.size());
  for (std::size_t o = 0; o < gpu.meshes.size(); ++o) {
    const Mesh& mesh = gpu.meshes[o];
    glUniformMatrix4fv(modelView, 1, GL_FALSE, toFloat(camera.view * gpu.transforms[o]).data());
    glUniform1ui(object, GLuint(o + 1));
    gpu.materials[o].twoSided ? glDisable(GL_CULL_FACE) : glEnable(GL_CULL_FACE);
    glBindVertexArray(mesh.vertexArray());
    GLint elements = 0;
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &elements);
    v.indices[o].resize(mesh.indexCount());
    if (elements != 0 && mesh.indexCount() > 0)
      glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, GLsizeiptr(mesh.indexCount() * sizeof(std::uint32_t)),
                         v.indices[o].data());
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.indexCount()), GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  glUseProgram(0);
  glDeleteProgram(*program);
  const Image ids = target.read();
  v.pixels.resize(gpu.meshes.size());
  for (std::size_t o = 0; o < gpu.meshes.size(); ++o) v.pixels[o].assign(gpu.meshes[o].triangleCount(), 0);
  for (std::size_t i = 0; i + 3 < ids.pixels.size(); i += 4) {
    const std::uint8_t* p = &ids.pixels[i];
    if (p[3] == 0) continue;
    const std::size_t o = std::size_t(p[3]) - 1;
    const std::uint32_t t = std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16;
    if (o < v.pixels.size() && t < v.pixels[o].size()) ++v.pixels[o][t];
  }
  return v;
}

}  // namespace

bool pricedByTheOracle(const Method& method) {
  return method.peer == Peer::Library && (method.family == "uniform" || method.family == "adaptive") &&
         method.config.pattern == TessellationPattern::Native;
}

OracleCurve::OracleCurve(const std::vector<PatchErrors>& patches) {
  for (const PatchErrors& e : patches) {
    if (!(e[0] > 0)) continue;
    baseTriangles_ += 1;
    baseError_ += e[1];
    hullSegments(e, segments_);
  }
  std::sort(segments_.begin(), segments_.end(),
            [](const Segment& a, const Segment& b) { return a.removed * b.triangles > b.removed * a.triangles; });
}

double OracleCurve::trianglesFor(double error) const {
  double t = baseTriangles_, e = baseError_;
  if (e <= error) return t;
  for (const Segment& s : segments_) {
    if (e - s.removed <= error) return t + s.triangles * (e - error) / s.removed;
    t += s.triangles;
    e -= s.removed;
  }
  return -1;
}

double OracleCurve::priceFor(double error) const {
  double e = baseError_;
  for (const Segment& s : segments_) {
    if (e - s.removed <= error) return s.removed / s.triangles;
    e -= s.removed;
  }
  return 0;
}

Status runLevelOracle(const Context& context, const Plan& plan, const std::vector<io::Scene>& scenes,
                      const OracleOptions& options, const std::function<void(const OracleView&)>& onView) {
  for (std::size_t vi = 0; vi < plan.views.size(); ++vi) {
    const View& view = plan.views[vi];
    const io::Scene& scene = scenes[std::size_t(view.scene)];
    OracleView out;
    out.view = view.id(plan.scenes);
    Result<tools::GpuScene> gpu = tools::upload(context, scene);
    if (!gpu) return Error{out.view + ": " + gpu.error()};
    Result<OffscreenTarget> target = OffscreenTarget::create(context, view.width, view.height);
    if (!target) return Error{out.view + ": " + target.error()};
    const Camera camera = viewCamera(scene, view);
    const std::vector<Light> lights = tools::defaultLights(scene, view.lights);

    // Gouraud's images against Phong's: the check of the model at level 1.
    Config phong;
    phong.mode = ShadingMode::Phong;
    Result<Renderer> renderer = Renderer::create(context, phong);
    if (!renderer) return Error{out.view + ": " + renderer.error()};
    renderer->setCamera(camera);
    if (Status s = renderer->setLights(lights); !s) return Error{out.view + ": " + s.error()};
    Image images[2];
    for (int i = 0; i < 2; ++i) {
      Config c = phong;
      c.mode = i == 0 ? ShadingMode::Phong : ShadingMode::Gouraud;
      if (Status s = renderer->setConfig(c); !s) return Error{out.view + ": " + s.error()};
      target->clear(kBackground, 0.0f);
      if (Status s = tools::drawScene(context, *renderer, *gpu, nullptr, view.shininess); !s)
        return Error{out.view + ": " + s.error()};
      images[i] = target->read();
    }
    out.gouraudImagePsnr = compareImages(images[0], images[1]).psnr;

    // Every patch's error at every level.
    Config adaptive;
    adaptive.mode = ShadingMode::Subdivision;
    adaptive.adaptive = true;
    std::vector<PatchErrors> errors;
    // Per object, its patches (by corners, as the mesh is uploaded: split at its creases, whose
    // vertex ids capture() reports) into `errors`.
    std::vector<std::map<Corners, std::size_t>> patchOf(scene.objects.size());
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
      const io::SceneObject& object = scene.objects[o];
      const Material material = materialFor(*gpu, o, view.shininess);
      out.textured = out.textured || material.baseColourTexture != 0;
      shading::CreaseSplit split;
      const MeshData& uploaded = shading::splitAtCreases(object.mesh, split) ? split.mesh : object.mesh;
      const shading::MeshGeometry g{uploaded.positions, uploaded.normals, uploaded.indices, {}, {}};
      shading::FrameBlock block;
      shading::packFrame(block, {camera, material, lights, adaptive, context.info().maxTessGenLevel},
                         object.transform);
      const shading::PatchCeilings model(g, block, kOracleTop, adaptive.cullBackFaces && !material.twoSided);
      for (std::uint32_t t = 0; 3 * std::size_t(t) < g.indices.size(); ++t) {
        patchOf[o][canonical(g.indices[3 * t], g.indices[3 * t + 1], g.indices[3 * t + 2])] = errors.size();
        PatchErrors e{};
        e[0] = model.pixels(t);
        if (e[0] > 0) {
          // About two samples a pixel, at least 16 and at most 48^2 a level.
          const int sides = std::clamp(int(std::ceil(std::sqrt(2.0 * e[0]))), 4, 48);
          for (int n = 1; n <= kOracleTop; ++n) e[std::size_t(n)] = e[0] * double(model.latticeError(t, n, sides));
          ++out.patches;
          out.pixels += e[0];
        }
        errors.push_back(e);
      }
    }
    // Each patch's error over the pixels the frame shows of it: a patch behind another holds none.
    // errors[i][0] stays its window area (a patch on screen, generated whether seen or not).
    const Visibility visible = visiblePixels(*gpu, camera, *target);
    out.visibility = visible.missing.empty();
    out.visibilityMissing = visible.missing;
    std::vector<double> shown(errors.size(), -1.0);  // pixels the frame shows of each patch; -1 unknown
    if (out.visibility) {
      std::fill(shown.begin(), shown.end(), 0.0);
      for (std::size_t o = 0; o < scene.objects.size(); ++o)
        for (std::size_t t = 0; t < visible.pixels[o].size(); ++t) {
          if (visible.pixels[o][t] == 0) continue;
          const std::uint32_t* c = &visible.indices[o][3 * t];
          const auto found = patchOf[o].find(canonical(c[0], c[1], c[2]));
          if (found == patchOf[o].end()) {
            ++out.unmatched;
            continue;
          }
          shown[found->second] += double(visible.pixels[o][t]);
        }
      out.pixels = 0;
      for (std::size_t i = 0; i < errors.size(); ++i) {
        if (!(errors[i][0] > 0)) continue;
        const double share = std::min(shown[i] / errors[i][0], 1.0);
        for (int n = 1; n <= kOracleTop; ++n) errors[i][std::size_t(n)] *= share;
        out.pixels += shown[i];
      }
    }
    double gouraud = 0;
    for (const PatchErrors& e : errors) gouraud += e[0] > 0 ? e[1] : 0.0;
    out.gouraudModelPsnr = psnrOf(gouraud, out.pixels);
    const OracleCurve oracle(errors);

    // Each uniform level and adaptive target, captured and priced.
    for (const Method& method : plan.methods[vi]) {
      if (!pricedByTheOracle(method)) continue;
      if (method.estimatedTriangles > options.maxTriangles) continue;
      if (Status s = renderer->setConfig(method.config); !s) return Error{out.view + ": " + s.error()};
      OracleRun run;
      run.method = method.label();
      run.level = method.level();
      run.errorTarget = method.config.adaptive ? method.config.errorTarget : 0.0f;
      double error = 0;
      std::vector<std::array<float, 4>> levels(errors.size(), {0, 0, 0, 0});  // outer 0-2, inner; 0: not drawn
      for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        if (Status s = renderer->setMaterial(materialFor(*gpu, o, view.shininess)); !s)
          return Error{out.view + ": " + s.error()};
        auto captured = renderer->capture(gpu->meshes[o], scene.objects[o].transform);
        if (!captured) return Error{out.view + " " + run.method + ": " + captured.error()};
        run.triangles += captured->size() / 3;
        for (const Renderer::CapturedVertex& v : *captured) {
          const auto found = patchOf[o].find(
              canonical(std::uint32_t(v.corners[0]), std::uint32_t(v.corners[1]), std::uint32_t(v.corners[2])));
          if (found == patchOf[o].end()) {
            ++out.unmatched;
            continue;
          }
          std::array<float, 4>& l = levels[found->second];
          const float got[4] = {v.outerLevels[0], v.outerLevels[1], v.outerLevels[2], v.innerLevel};
          for (std::size_t k = 0; k < 4; ++k) l[k] = std::max(l[k], std::max(got[k], 1.0f));
        }
      }
      // Each patch at the highest of its levels. A patch the GPU culled is one the reference culls
      // too, unless the model gives it pixels the GPU's margin does not: it counts at level 1.
      std::vector<int> highest(errors.size(), 1);
      for (std::size_t i = 0; i < errors.size(); ++i) {
        const float l = *std::max_element(levels[i].begin(), levels[i].end());
        highest[i] = std::clamp(int(std::lround(l)), 1, kOracleTop);
        if (!(errors[i][0] > 0)) continue;
        error += errors[i][std::size_t(highest[i])];
        run.pricedTriangles += nativeTriangles(highest[i]);
      }
      run.modelPsnr = psnrOf(error, out.pixels);
      run.oracleTriangles = oracle.trianglesFor(error);
      out.runs.push_back(run);
      if (run.method != options.patchesOf) continue;
      // Per patch: the run's levels against the oracle's at the same error.
      const std::string file = (std::filesystem::path(options.patchesDir) / (out.view + ".csv")).string();
      std::ofstream f(file);
      if (!f) return Error{file + ": cannot write"};
      f << "patch,pixels,visible_pixels,outer0,outer1,outer2,inner,oracle_level,error_level1,error_run,error_oracle\n";
      const double price = oracle.priceFor(error);
      char line[256];
      for (std::size_t i = 0; i < errors.size(); ++i) {
        if (!(errors[i][0] > 0)) continue;
        const int best = oracleLevel(errors[i], price);
        std::snprintf(line, sizeof line, "%zu,%.1f,%.0f,%g,%g,%g,%g,%d,%.4g,%.4g,%.4g\n", i, errors[i][0], shown[i],
                      double(levels[i][0]), double(levels[i][1]), double(levels[i][2]), double(levels[i][3]), best,
                      errors[i][1], errors[i][std::size_t(highest[i])], errors[i][std::size_t(best)]);
        f << line;
      }
    }
    onView(out);
  }
  return Status::success();
}

Status writeOracleCsv(const std::string& path, const std::vector<OracleView>& views) {
  std::ofstream f(path);
  if (!f) return Error{path + ": cannot write"};
  f << "view,patches,pixels,visibility,gouraud_image_psnr,gouraud_model_psnr,textured,unmatched,method,level,"
       "error_target,triangles,priced_triangles,model_psnr,oracle_triangles\n";
  char line[512];
  for (const OracleView& v : views)
    for (const OracleRun& r : v.runs) {
      std::snprintf(line, sizeof line, "%s,%zu,%.0f,%d,%.3f,%.3f,%d,%zu,%s,%d,%g,%llu,%.0f,%.3f,%.1f\n",
                    v.view.c_str(), v.patches, v.pixels, int(v.visibility), v.gouraudImagePsnr, v.gouraudModelPsnr,
                    int(v.textured), v.unmatched, r.method.c_str(), r.level, double(r.errorTarget),
                    static_cast<unsigned long long>(r.triangles), r.pricedTriangles, r.modelPsnr, r.oracleTriangles);
      f << line;
    }
  return f ? Status::success() : Status(Error{path + ": write failed"});
}

namespace {

// Uniform's triangles at a model PSNR, log-linear between its levels; < 0 outside their range.
double uniformTrianglesAt(const std::vector<const OracleRun*>& uniform, double psnr) {
  for (std::size_t i = 1; i < uniform.size(); ++i) {
    const OracleRun& a = *uniform[i - 1];
    const OracleRun& b = *uniform[i];
    if (psnr < a.modelPsnr || psnr > b.modelPsnr || !(b.modelPsnr > a.modelPsnr)) continue;
    const double f = (psnr - a.modelPsnr) / (b.modelPsnr - a.modelPsnr);
    const double la = std::log(double(a.triangles)), lb = std::log(double(b.triangles));
    return std::exp(la + f * (lb - la));
  }
  return -1;
}

std::string ratio(double a, double b) {
  if (!(a > 0) || !(b > 0)) return "";
  char s[32];
  std::snprintf(s, sizeof s, "%.2f", a / b);
  return s;
}

}  // namespace

Status writeOracleMarkdown(const std::string& path, const std::vector<OracleView>& views) {
  std::ofstream f(path);
  if (!f) return Error{path + ": cannot write"};
  f << "| mesh | patches | Gouraud dB: image / model | oracle / uniform at L4, L8, L16 | adaptive e1, e2, e4, e8: "
       "triangles / uniform's at its model PSNR | adaptive / oracle |\n|---|---|---|---|---|---|\n";
  for (const OracleView& v : views) {
    std::vector<const OracleRun*> uniform;
    for (const OracleRun& r : v.runs)
      if (r.level > 0) uniform.push_back(&r);
    std::sort(uniform.begin(), uniform.end(),
              [](const OracleRun* a, const OracleRun* b) { return a->modelPsnr < b->modelPsnr; });
    std::string atLevels, overUniform, overOracle;
    for (int level : {4, 8, 16}) {
      std::string cell;
      for (const OracleRun* r : uniform)
        if (r->level == level) cell = ratio(r->oracleTriangles, double(r->triangles));
      atLevels += (atLevels.empty() ? "" : ", ") + (cell.empty() ? std::string("-") : cell);
    }
    for (float t : {1.0f, 2.0f, 4.0f, 8.0f}) {
      std::string u = "-", o = "-";
      for (const OracleRun& r : v.runs)
        if (r.level < 0 && r.errorTarget == t) {
          const std::string a = ratio(double(r.triangles), uniformTrianglesAt(uniform, r.modelPsnr));
          const std::string b = ratio(double(r.triangles), r.oracleTriangles);
          if (!a.empty()) u = a;
          if (!b.empty()) o = b;
        }
      overUniform += (overUniform.empty() ? "" : ", ") + u;
      overOracle += (overOracle.empty() ? "" : ", ") + o;
    }
    char head[256];
    std::snprintf(head, sizeof head, "| %s%s%s | %zu | %.2f / %.2f | ", v.view.c_str(), v.textured ? " (textured)" : "",
                  v.visibility ? "" : " (no visibility)",
                  v.patches, v.gouraudImagePsnr, v.gouraudModelPsnr);
    f << head << atLevels << " | " << overUniform << " | " << overOracle << " |\n";
  }
  return f ? Status::success() : Status(Error{path + ": write failed"});
}

}  // namespace fdphong::bench
