// OBJ numbers are never changed silently: every number of a v, vn and vt line must be read
// completely and be finite (else an error naming file, line and token), face corners must be
// integers, and positions are read in double and re-centred per object (the offset moves into
// the object's transform) so a mesh far from the origin keeps its shape.
#include "io_test_util.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

using namespace fdphong;
using namespace fdphong::io;
using iotest::mentions;

namespace {

Result<Scene> fromText(const std::string& text, const std::string& name) {
  return loadObjFromMemory(text.data(), text.size(), name);
}

// The error of loading `text` as `name`; fails the test when it loads.
std::string errorOf(const std::string& text, const std::string& name) {
  return iotest::loadFailure(fromText(text, name), name);
}

const std::string kTriangle = "f 1 2 3\n";

// One unit of float rounding at magnitude x.
double ulpAt(double x) {
  float f = float(std::fabs(x));
  return double(std::nextafter(f, std::numeric_limits<float>::infinity()) - f);
}

}  // namespace

// --- bad numbers: file, line and token named ---

TEST(ObjNumbers, NaNIsAnErrorNamingFileLineAndToken) {
  std::string e = errorOf("v 0 0 0\nv nan 0 0\nv 0 1 0\n" + kTriangle, "nan.obj");
  EXPECT_TRUE(mentions(e, "nan.obj:2: \"nan\" is not a finite number")) << e;
  e = errorOf("v 0 0 0\nv 1 0 0\nv 0 -NaN 0\n" + kTriangle, "nan2.obj");
  EXPECT_TRUE(mentions(e, "nan2.obj:3: \"-NaN\" is not a finite number")) << e;
}

TEST(ObjNumbers, InfinityIsAnError) {
  for (const char* token : {"inf", "-inf", "+Infinity", "INF"}) {
    std::string e = errorOf(std::string("v 0 0 0\nv 1 0 0\nv 0 1 ") + token + "\n" + kTriangle, "inf.obj");
    EXPECT_TRUE(mentions(e, std::string("inf.obj:3: \"") + token + "\" is not a finite number")) << e;
  }
}

TEST(ObjNumbers, OverflowIsAnError) {
  std::string e = errorOf("v 0 0 0\nv 1e999 0 0\nv 0 1 0\n" + kTriangle, "huge.obj");
  EXPECT_TRUE(mentions(e, "huge.obj:2: \"1e999\" is not a finite number")) << e;
  // Finite in double but not in float (positions, normals and texture coordinates are floats).
  e = errorOf("v 0 0 0\nv 0 4e38 0\nv 0 1 0\n" + kTriangle, "float.obj");
  EXPECT_TRUE(mentions(e, "float.obj:2: \"4e38\"")) << e;
  EXPECT_TRUE(mentions(e, "float range")) << e;
}

TEST(ObjNumbers, TrailingGarbageIsAnError) {
  std::string e = errorOf("v 0 0 0\nv 1.0x 2 3\nv 0 1 0\n" + kTriangle, "garbage.obj");
  EXPECT_TRUE(mentions(e, "garbage.obj:2: \"1.0x\" is not a number")) << e;
  for (const char* token : {"1,5", "--1", "1e", "1e+", ".", "0x10", "1.2.3", "abc", "1e5x", "+"}) {
    e = errorOf(std::string("v 0 0 0\nv 1 0 0\nv 0 ") + token + " 0\n" + kTriangle, "garbage.obj");
    EXPECT_TRUE(mentions(e, std::string("garbage.obj:3: \"") + token + "\" is not a number")) << e;
  }
}

TEST(ObjNumbers, BadNormalsAndTexCoordsToo) {
  std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  std::string e = errorOf(v + "vn 0 0 nan\nf 1//1 2//1 3//1\n", "vn.obj");
  EXPECT_TRUE(mentions(e, "vn.obj:4: \"nan\" is not a finite number")) << e;
  e = errorOf(v + "vt 0.5 0.5q\nf 1/1 2/1 3/1\n", "vt.obj");
  EXPECT_TRUE(mentions(e, "vt.obj:4: \"0.5q\" is not a number")) << e;
  e = errorOf(v + "vt 1e999 0\nf 1/1 2/1 3/1\n", "vtinf.obj");
  EXPECT_TRUE(mentions(e, "vtinf.obj:4: \"1e999\" is not a finite number")) << e;
}

TEST(ObjNumbers, TooFewOrTooManyComponents) {
  struct Case {
    const char* name;
    std::string lines;  // before the face line
    std::vector<std::string> named;  // what the error must say
  };
  const std::string v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const Case cases[] = {
      {"few.obj", "v 0 0 0\nv 1 0\nv 0 1 0\n", {"few.obj:2: ", "a v line needs 3 numbers", "this one has 2"}},
      {"none.obj", "v 0 0 0\nv\t\nv 0 1 0\n", {"none.obj:2: ", "this one has 0"}},
      {"five.obj", "v 0 0 0\nv 1 0 0 1 1\nv 0 1 0\n", {"five.obj:2: ", "this one has 5"}},
      {"vnfew.obj", v3 + "vn 0 1\n", {"vnfew.obj:4: ", "a vn line needs 3 numbers"}},
      {"vnmany.obj", v3 + "vn 0 0 1 0\n", {"vnmany.obj:4: ", "this one has 4"}},
      {"vtfew.obj", v3 + "vt 0.5\n", {"vtfew.obj:4: ", "a vt line needs 2 numbers"}},
  };
  for (const Case& c : cases) {
    const std::string e = errorOf(c.lines + kTriangle, c.name);
    for (const std::string& text : c.named) EXPECT_TRUE(mentions(e, text)) << e;
  }
}

TEST(ObjNumbers, FaceCornersMustBeIntegers) {
  std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";
  for (const char* corner : {"3.5", "3x", "x", "3/1.5", "3//1e0", "3/1/1/1", "3/", "3//", "+"}) {
    std::string e = errorOf(v + "# a comment\nf 1 2 " + corner + "\n", "face.obj");
    EXPECT_TRUE(mentions(e, std::string("face.obj:7: \"") + corner + "\" is not a face corner")) << e;
  }
  std::string e = errorOf(v + "f 1 2 99999999999\n", "bigindex.obj");
  EXPECT_TRUE(mentions(e, "bigindex.obj:6: \"99999999999\"")) << e;
}

TEST(ObjNumbers, LineNumbersCountEveryLineEnding) {
  // CRLF, blank lines, comments and a lone CR (old Mac) all count as line ends, as tinyobjloader reads them.
  std::string e = errorOf("# header\r\n\r\nv 0 0 0\r\nv 1 0 0\rv 0 nan 0\n" + kTriangle, "endings.obj");
  EXPECT_TRUE(mentions(e, "endings.obj:5: \"nan\"")) << e;
}

TEST(ObjNumbers, ByteOrderMarkDoesNotHideTheFirstVertex) {
  // tinyobjloader does not see "\xEF\xBB\xBFv" as a v line: vertex 1 would be lost.
  auto scene = fromText("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "bom.obj");
  ASSERT_TRUE(scene.ok()) << scene.error();
  EXPECT_EQ(scene->objects[0].mesh.positions.size(), 3u);
  EXPECT_NEAR(scene->boundsMax.x - scene->boundsMin.x, 1.0f, 1e-6f);
}

TEST(ObjNumbers, FileLoadNamesThePath) {
  std::string path = iotest::tempPath("bad-number.obj");
  iotest::writeFile(path, std::string("v 0 0 0\nv 1 0 0\nv 0 1 0x\n") + kTriangle);
  auto scene = loadObj(path);
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().rfind(path + ":3: \"0x\" is not a number", 0), 0u) << scene.error();
}

TEST(ObjNumbers, WhatTinyobjloaderAcceptsStillLoads) {
  // Optional w and vertex colours, a third texture coordinate, signs, leading and trailing dots,
  // exponents, tabs, a trailing comment and relative indices.
  std::string text =
      "v +1.5 -.5 2. 1\n"
      "v\t1E+2\t0.25e-1 0 0.5 0.5 0.5\n"
      "v 0 1 0 # the apex\n"
      "vt 0 0 0\nvt 1 0\nvt -0 1e-2\n"
      "vn 0 0 1\n"
      "f -3/1/1 -2/2/1 -1/3/1\n";
  auto scene = fromText(text, "ok.obj");
  ASSERT_TRUE(scene.ok()) << scene.error();
  ASSERT_EQ(scene->objects.size(), 1u);
  const SceneObject& o = scene->objects[0];
  ASSERT_EQ(o.mesh.positions.size(), 3u);
  const double expected[3][3] = {{1.5, -0.5, 2.0}, {100.0, 0.025, 0.0}, {0.0, 1.0, 0.0}};
  for (int i = 0; i < 3; ++i) {
    Vec3 p = o.mesh.positions[std::size_t(i)];
    Vec4 w = o.transform * Vec4{p.x, p.y, p.z, 1};
    EXPECT_NEAR(w.x, expected[i][0], 1e-5) << i;
    EXPECT_NEAR(w.y, expected[i][1], 1e-6) << i;
    EXPECT_NEAR(w.z, expected[i][2], 1e-6) << i;
  }
  EXPECT_NEAR(o.mesh.texCoords[2].y, 1.0f - 0.01f, 1e-7f);
}

// --- positions in double, re-centred per object ---

TEST(ObjRecentre, FarFromTheOriginKeepsFullPrecision) {
  // Two cubes of size 1 about 1e6 units out, with offsets float cannot hold.
  const double offset[2][3] = {{1000000.3, -2000000.7, 3000000.1}, {-1500000.9, 1000000.05, 999999.55}};
  std::string text;
  char line[160];
  for (int o = 0; o < 2; ++o) {
    text += "o cube" + std::to_string(o) + "\ns 1\n";  // smooth: one vertex a corner
    for (int k = 0; k < 8; ++k) {
      std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", offset[o][0] + (k & 1), offset[o][1] + ((k >> 1) & 1),
                    offset[o][2] + ((k >> 2) & 1));
      text += line;
    }
    int b = 8 * o;
    auto face = [&](int a, int c, int d, int e) {
      std::snprintf(line, sizeof line, "f %d %d %d %d\n", b + a, b + c, b + d, b + e);
      text += line;
    };
    face(1, 3, 4, 2);
    face(5, 6, 8, 7);
    face(1, 2, 6, 5);
    face(3, 7, 8, 4);
    face(1, 5, 7, 3);
    face(2, 4, 8, 6);
  }
  auto scene = fromText(text, "far.obj");
  ASSERT_TRUE(iotest::loadedUsable(scene));
  ASSERT_EQ(scene->objects.size(), 2u);
  for (int o = 0; o < 2; ++o) {
    const SceneObject& obj = scene->objects[std::size_t(o)];
    // The transform is a pure translation holding the offset (the cube's centre, rounded to float).
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(double(obj.transform(r, c)), r == c ? 1.0 : 0.0) << o;
      double centre = offset[o][r] + 0.5;
      EXPECT_NEAR(double(obj.transform(r, 3)), centre, ulpAt(centre)) << o << " axis " << r;
      EXPECT_EQ(double(obj.transform(r, 3)), double(float(double(obj.transform(r, 3))))) << "a float value";
    }
    ASSERT_EQ(obj.mesh.positions.size(), 8u);
    for (const Vec3& p : obj.mesh.positions) {
      // Which corner: relative positions are within the unit cube around the centre.
      const double rel[3] = {double(p.x), double(p.y), double(p.z)};
      for (int r = 0; r < 3; ++r) {
        double t = double(obj.transform(r, 3));
        double file = offset[o][r] + (rel[r] + t - offset[o][r] > 0.5 ? 1.0 : 0.0);
        // Relative to the transform, the position is accurate to 1e-6 of the mesh size (1).
        EXPECT_NEAR(rel[r] + t, file, 1e-6) << "object " << o << " axis " << r;
      }
      // World positions through Mat4 * Vec4 (float) are the file's within float rounding of 1e6.
      Vec4 w = obj.transform * Vec4{p.x, p.y, p.z, 1};
      const double world[3] = {double(w.x), double(w.y), double(w.z)};
      for (int r = 0; r < 3; ++r) {
        double file = offset[o][r] + (world[r] - offset[o][r] > 0.5 ? 1.0 : 0.0);
        EXPECT_NEAR(world[r], file, ulpAt(file)) << "object " << o << " axis " << r;
      }
    }
  }
  // World bounds include the transforms.
  const double lo[3] = {-1500000.9, -2000000.7, 999999.55}, hi[3] = {1000001.3, 1000001.05, 3000001.1};
  const float bmin[3] = {scene->boundsMin.x, scene->boundsMin.y, scene->boundsMin.z};
  const float bmax[3] = {scene->boundsMax.x, scene->boundsMax.y, scene->boundsMax.z};
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(double(bmin[r]), lo[r], ulpAt(lo[r])) << r;
    EXPECT_NEAR(double(bmax[r]), hi[r], ulpAt(hi[r])) << r;
  }
}

TEST(ObjRecentre, NearTheOriginWorldPositionsAreUnchanged) {
  // The same cube near the origin: world positions equal the file's up to float rounding.
  auto scene = fromText("v 0.1 0.2 0.3\nv 1.1 0.2 0.3\nv 1.1 1.2 0.3\nv 0.1 1.2 0.3\nf 1 2 3 4\n", "near.obj");
  ASSERT_TRUE(scene.ok()) << scene.error();
  const SceneObject& o = scene->objects[0];
  const float file[4][3] = {{0.1f, 0.2f, 0.3f}, {1.1f, 0.2f, 0.3f}, {1.1f, 1.2f, 0.3f}, {0.1f, 1.2f, 0.3f}};
  ASSERT_EQ(o.mesh.positions.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    Vec3 p = o.mesh.positions[i];
    Vec4 w = o.transform * Vec4{p.x, p.y, p.z, 1};
    EXPECT_NEAR(w.x, file[i][0], 2e-7f);
    EXPECT_NEAR(w.y, file[i][1], 2e-7f);
    EXPECT_NEAR(w.z, file[i][2], 2e-7f);
  }
  EXPECT_NEAR(scene->boundsMin.x, 0.1f, 2e-7f);
  EXPECT_NEAR(scene->boundsMax.y, 1.2f, 2e-7f);
}
