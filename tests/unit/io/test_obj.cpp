// OBJ loading: assimp-testmodels' OBJ files, the project's assets and generated good and bad text.
#include "io_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace fdphong;
using namespace fdphong::io;
using iotest::allWarnings;
using iotest::expectUsable;
using iotest::loadFailure;
using iotest::mentions;

namespace {

Result<Scene> fromText(const std::string& text, const std::string& name, const std::string& mtl = {}) {
  return loadObjFromMemory(text.data(), text.size(), name, mtl);
}

// The error of loading `text` as `name`; fails the test when it loads.
std::string errorOf(const std::string& text, const std::string& name) {
  return loadFailure(fromText(text, name), name);
}

}  // namespace

TEST(Obj, Spider) {
  auto scene = loadObj(iotest::assimpModel("OBJ/spider.obj"));
  ASSERT_TRUE(iotest::loadedUsable(scene));
  EXPECT_GT(scene->objects.size(), 3u);
  EXPECT_GT(scene->triangleCount(), 1000u);
  bool textured = false;
  for (auto& o : scene->objects) textured |= o.textureIndex >= 0;
  EXPECT_TRUE(textured);  // spider.mtl's map_Kd JPEGs
}

TEST(Obj, BoxQuadsTriangulated) {
  auto scene = loadObj(iotest::assimpModel("OBJ/box.obj"));
  ASSERT_TRUE(iotest::loadedUsable(scene));
  EXPECT_EQ(scene->triangleCount(), 12u);  // six quads
}

TEST(Obj, ConcavePolygonEarClipped) {
  // An L-shaped hexagon: a fan from vertex 0 would cover the notch; ear clipping does not.
  auto scene = fromText("v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n", "l.obj");
  ASSERT_TRUE(iotest::loadedUsable(scene));
  const auto& m = scene->objects[0].mesh;
  ASSERT_EQ(m.triangleCount(), 4u);
  float area = 0;
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    Vec3 c = cross(m.positions[m.indices[i + 1]] - m.positions[m.indices[i]],
                   m.positions[m.indices[i + 2]] - m.positions[m.indices[i]]);
    EXPECT_GT(c.z, 0.0f);  // every triangle keeps the polygon's winding
    area += c.z * 0.5f;
  }
  EXPECT_NEAR(area, 3.0f, 1e-5f);
}

TEST(Obj, WithAndWithoutNormalsAndTexCoords) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n";
  auto plain = fromText(v + "f 1 2 3 4\n", "plain.obj");
  ASSERT_TRUE(iotest::loadedUsable(plain));
  EXPECT_TRUE(plain->objects[0].mesh.texCoords.empty());
  EXPECT_NEAR(plain->objects[0].mesh.normals[0].z, 1.0f, 1e-6f);  // computed
  auto uv = fromText(v + "f 1/1 2/2 3/3 4/4\n", "uv.obj");
  ASSERT_TRUE(uv.ok()) << uv.error();
  ASSERT_EQ(uv->objects[0].mesh.texCoords.size(), 4u);
  EXPECT_FLOAT_EQ(uv->objects[0].mesh.texCoords[0].y, 1.0f);  // OBJ v=0 (bottom) -> fdphong top-row convention
  auto both = fromText(v + "f 1/1/1 2/2/1 3/3/1 4/4/1\n", "both.obj");
  ASSERT_TRUE(iotest::loadedUsable(both));
  auto n = fromText(v + "f 1//1 2//1 3//1\n", "n.obj");
  ASSERT_TRUE(n.ok()) << n.error();
  EXPECT_EQ(n->objects[0].mesh.triangleCount(), 1u);
}

// Without `vn`, the smoothing groups decide the normals, as the format defines them: faces in group
// 0 (no `s` line, `s 0`, `s off`) are flat, each with its own vertices and its face normal; faces of
// one group g > 0 share their vertices' normals, averaged over the group's faces only.
TEST(Obj, NormalsWithoutVnFollowTheSmoothingGroups) {
  const std::string cube =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
  const std::string faces =
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  const auto faceNormalsOnly = [](const MeshData& m) {
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
      Vec3 face = normalize(cross(m.positions[m.indices[t + 1]] - m.positions[m.indices[t]],
                                  m.positions[m.indices[t + 2]] - m.positions[m.indices[t]]));
      for (int c = 0; c < 3; ++c)
        if (dot(m.normals[m.indices[t + std::size_t(c)]], face) < 1.0f - 1e-6f) return false;
    }
    return true;
  };
  for (const char* off : {"", "s off\n", "s 0\n"}) {
    auto flat = fromText(cube + off + faces, "flat.obj");
    ASSERT_TRUE(iotest::loadedUsable(flat)) << off;
    const MeshData& m = flat->objects[0].mesh;
    EXPECT_EQ(m.positions.size(), 24u) << off;  // four corners a face
    EXPECT_TRUE(faceNormalsOnly(m)) << off;
  }
  auto smooth = fromText(cube + "s 1\n" + faces, "smooth.obj");
  ASSERT_TRUE(iotest::loadedUsable(smooth));
  const MeshData& m = smooth->objects[0].mesh;
  ASSERT_EQ(m.positions.size(), 8u);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {  // the corner's diagonal, out of the cube
    Vec3 out = normalize(m.positions[i] - Vec3{0, 0, 0});
    EXPECT_GT(dot(m.normals[i], out), 0.99f) << i;
  }
  // Two groups: the top and the bottom smooth among themselves (each a single face: flat), the sides
  // in a group of their own; the top's corners are not shared with the sides.
  auto two = fromText(cube + "s 2\nf 1 4 3 2\nf 5 6 7 8\ns 1\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n",
                      "two.obj");
  ASSERT_TRUE(iotest::loadedUsable(two));
  const MeshData& t = two->objects[0].mesh;
  EXPECT_EQ(t.positions.size(), 16u);
  for (std::size_t i = 0; i < t.positions.size(); ++i) {
    const Vec3& n = t.normals[i];
    const bool capCorner = std::abs(std::abs(n.z) - 1.0f) < 1e-6f;  // a cap's own corner: its face normal
    const bool sideCorner = std::abs(n.z) < 1e-6f && std::abs(std::abs(n.x) - std::abs(n.y)) < 1e-6f;
    EXPECT_TRUE(capCorner || sideCorner) << i << ": " << n.x << " " << n.y << " " << n.z;
  }
}

// Corners with `vn` keep the file's normal where other corners of the object have none; those get
// the computed one, and no warning (only a zero-length `vn` is worth one).
TEST(Obj, CornersWithVnKeepTheirsBesideCornersWithout) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nvn 0 0.6 0.8\n";
  auto scene = fromText(v + "f 1//1 2//1 3//1 4//1\nf 2 5 6 3\n", "mixed.obj");
  ASSERT_TRUE(iotest::loadedUsable(scene));
  EXPECT_TRUE(allWarnings(*scene).empty()) << allWarnings(*scene);
  const MeshData& m = scene->objects[0].mesh;
  ASSERT_EQ(m.positions.size(), 8u);  // the second face's corners are its own (no vn, no s: flat)
  int kept = 0, computed = 0;
  for (const Vec3& n : m.normals) {
    kept += std::abs(n.y - 0.6f) < 1e-6f && std::abs(n.z - 0.8f) < 1e-6f;
    computed += std::abs(n.z - 1.0f) < 1e-6f;
  }
  EXPECT_EQ(kept, 4);
  EXPECT_EQ(computed, 4);
  auto zero = fromText(v + "vn 0 0 0\nf 1//2 2//2 3//2 4//2\nf 2 5 6 3\n", "zero.obj");
  ASSERT_TRUE(iotest::loadedUsable(zero));
  EXPECT_TRUE(mentions(allWarnings(*zero), "4 zero-length normals replaced")) << allWarnings(*zero);
}

TEST(Obj, MtlColoursAndShininess) {
  std::string mtl = "newmtl red\nKa 0 0 0\nKd 0.8 0.1 0.1\nKs 0.5 0.5 0.5\nNs 200\nnewmtl blue\nKd 0 0 1\nNs 5000\n";
  auto scene = fromText("mtllib x.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl red\nf 1 2 3\nusemtl blue\nf 1 3 4\n",
                        "mtl.obj", mtl);
  ASSERT_TRUE(scene.ok()) << scene.error();
  ASSERT_EQ(scene->objects.size(), 2u);  // one object per material
  const Material* red = nullptr;
  const Material* blue = nullptr;
  for (auto& o : scene->objects) (mentions(o.name, "red") ? red : blue) = &o.material;
  ASSERT_TRUE(red && blue);
  EXPECT_FLOAT_EQ(red->diffuse.x, 0.8f);
  EXPECT_FLOAT_EQ(red->specular.y, 0.5f);
  EXPECT_FLOAT_EQ(red->shininess, 200.0f);
  EXPECT_FLOAT_EQ(blue->shininess, 1024.0f);  // clamped
}

TEST(Obj, MissingMtlIsAWarning) {
  std::string path = iotest::tempPath("nomtl.obj");
  iotest::writeFile(path, std::string("mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl gone\nf 1 2 3\n"));
  auto scene = loadObj(path);
  ASSERT_TRUE(scene.ok()) << scene.error();
  EXPECT_TRUE(mentions(allWarnings(*scene), "missing.mtl")) << allWarnings(*scene);
}

TEST(Obj, LinesAndPointsWarned) {
  auto scene = fromText("v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\np 3\nf 1 2 3\n", "lp.obj");
  ASSERT_TRUE(scene.ok()) << scene.error();
  EXPECT_TRUE(mentions(allWarnings(*scene), "lines are skipped")) << allWarnings(*scene);
}

TEST(Obj, DegenerateTrianglesGiveNoNaN) {
  auto scene = fromText("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 0 0\nvn 0 0 0\nf 1//1 2//1 3//1\nf 1 4 2\n", "degenerate.obj");
  ASSERT_TRUE(iotest::loadedUsable(scene));
}

TEST(ObjBad, OutOfRangeIndex) {
  std::string e = errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "range.obj");
  EXPECT_TRUE(mentions(e, "range.obj: ")) << e;
  EXPECT_TRUE(mentions(e, "out of range")) << e;
  e = errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//4\n", "nrange.obj");
  EXPECT_TRUE(mentions(e, "nrange.obj: face 1")) << e;
}

TEST(ObjBad, NaNCoordinates) {
  // Never loaded as 0 or Inf (tinyobjloader's reading): an error naming file, line and token
  // (every bad-number case is in test_obj_numbers.cpp).
  std::string e = errorOf("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "nan.obj");
  EXPECT_TRUE(mentions(e, "nan.obj:2: \"nan\" is not a finite number")) << e;
  e = errorOf("v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n", "inf.obj");
  EXPECT_TRUE(mentions(e, "inf.obj:2: \"1e999\" is not a finite number")) << e;
}

TEST(ObjBad, EmptyBinaryAndMissing) {
  std::string e = errorOf("", "empty.obj");
  EXPECT_TRUE(mentions(e, "empty.obj: the file is empty")) << e;
  e = errorOf(std::string("v 0 0 0\0\x01\x02", 10), "binary.obj");
  EXPECT_TRUE(mentions(e, "binary.obj: ")) << e;
  e = errorOf("v 0 0 0\nv 1 0 0\n", "nofaces.obj");
  EXPECT_TRUE(mentions(e, "nofaces.obj: contains no faces")) << e;
  e = loadFailure(loadObj(iotest::tempPath("nope.obj")), "nope.obj");
  EXPECT_TRUE(mentions(e, "nope.obj: file not found")) << e;
}

TEST(ObjBad, AssimpOddFilesDoNotCrash) {
  for (const char* f : {"OBJ/box_UTF16BE.obj", "OBJ/box_longline.obj", "OBJ/concave_polygon.obj", "OBJ/point_cloud.obj",
                        "OBJ/testline.obj", "OBJ/testpoints.obj", "OBJ/number_formats.obj", "OBJ/empty_mat.obj",
                        "OBJ/box_without_lineending.obj", "OBJ/regr01.obj"}) {
    std::string path = iotest::assimpModel(f);
    auto scene = loadObj(path);
    // "<path>: problem" or, for a bad line, "<path>:<line>: problem".
    if (!scene.ok()) {
      EXPECT_EQ(scene.error().rfind(path + ":", 0), 0u) << scene.error();
    } else {
      expectUsable(*scene);
    }
  }
  // number_formats.obj has "3.1+e2" on line 11, which tinyobjloader reads as 3.1.
  auto formats = loadObj(iotest::assimpModel("OBJ/number_formats.obj"));
  ASSERT_FALSE(formats.ok());
  EXPECT_TRUE(mentions(formats.error(), "number_formats.obj:11: \"3.1+e2\" is not a number")) << formats.error();
}

// Two objects meeting along an edge are two draws: io marks the edge's vertices in both, so the
// cluster tier keeps it at level 1 on both sides (MeshData::seams). A third object that only
// touches them at a corner, and an edge used twice within one object, are not seams.
TEST(Obj, EdgesTwoObjectsShareAreMarkedInBoth) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nv 3 1 0\n"
      "g left\nf 1 2 3\nf 1 3 4\n"  // the edge 2-3 is shared with "right"; 1-3 twice within "left"
      "g right\nf 2 5 6\nf 2 6 3\n"
      "g corner\nf 6 5 7\n";  // shares 5-6 with "right": a seam there too
  auto scene = fromText(text, "seams.obj");
  ASSERT_TRUE(scene) << scene.error();
  ASSERT_EQ(scene->objects.size(), 3u);
  // The marked vertices in world space; the three objects share one centre (they share positions).
  auto marked = [&](std::size_t object) {
    const SceneObject& o = scene->objects[object];
    EXPECT_EQ(std::memcmp(o.transform.m, scene->objects[0].transform.m, sizeof o.transform.m), 0) << object;
    std::vector<std::vector<double>> out;
    for (std::size_t i = 0; i < o.mesh.seams.size(); ++i)
      if (o.mesh.seams[i])
        out.push_back({o.mesh.positions[i].x + o.transform(0, 3), o.mesh.positions[i].y + o.transform(1, 3)});
    std::sort(out.begin(), out.end());
    return out;
  };
  using P = std::vector<std::vector<double>>;
  EXPECT_EQ(marked(0), (P{{1, 0}, {1, 1}}));
  EXPECT_EQ(marked(1), (P{{1, 0}, {1, 1}, {2, 0}, {2, 1}}));
  EXPECT_EQ(marked(2), (P{{2, 0}, {2, 1}}));

  // Under another transform the same positions are not one edge.
  scene->objects[1].transform = scene->objects[1].transform * translation(Vec3{0, 0, 1});
  markSharedEdges(*scene);
  for (const SceneObject& o : scene->objects) EXPECT_TRUE(o.mesh.seams.empty()) << o.name;
}

TEST(Obj, SpiderMarksTheEdgesTwoOfItsPartsShare) {
  auto scene = loadObj(iotest::assimpModel("OBJ/spider.obj"));
  ASSERT_TRUE(iotest::loadedUsable(scene));
  std::size_t objectsWithSeams = 0;
  for (auto& o : scene->objects) objectsWithSeams += !o.mesh.seams.empty();
  EXPECT_EQ(objectsWithSeams, 2u);  // "Brust" and "OK" share 12 edges; no other two objects share one
}
