// Body import from files: the shared bodies (metres; decimetres with quads and the origin mid-body),
// bodies in other axes, and bad files that must give a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "body/body_data.h"
#include "body/test_meshes.h"
#include "seamster/body/body_topology.h"
#include "seamster/io/body_import.h"

namespace seamster {
namespace {

const std::filesystem::path kBadBodies = std::filesystem::path(SEAMSTER_TEST_DATA) / "bodies";

void bounds(const TriMesh& mesh, Vec3& lo, Vec3& hi) {
  lo = Vec3::Constant(1e9);
  hi = Vec3::Constant(-1e9);
  for (const Vec3& p : mesh.vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

/// Writes `mesh` as an OBJ with each vertex mapped by `transform`.
template <class Transform>
std::filesystem::path writeObj(const TriMesh& mesh, const std::string& name, Transform&& transform) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream out(path);
  out.precision(17);
  for (const Vec3& p : mesh.vertices) {
    const Vec3 q = transform(p);
    out << "v " << q.x() << ' ' << q.y() << ' ' << q.z() << '\n';
  }
  for (const Triangle& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return path;
}

std::string allMessages(const Diagnostics& diag) {
  std::string text;
  for (const Diagnostic& d : diag.items()) text += d.message + "\n";
  return text;
}

TEST(BodyImport, GarmentCodeBodyKeepsItsCoordinates) {
  SEAMSTER_REQUIRE_MEAN_ALL(body);
  const BodyLoad load = loadBody(test::sharedBody("garmentcode/mean_all.obj"));
  ASSERT_TRUE(load.body) << allMessages(load.diagnostics);
  // The file has two vertices at one position where the surface touches itself: kept apart.
  ASSERT_EQ(load.diagnostics.items().size(), 1u) << allMessages(load.diagnostics);
  EXPECT_NE(load.diagnostics.items()[0].message.find("split 1 pinched vertex"), std::string::npos);
  EXPECT_EQ(load.body->unit, LengthUnit::Metre);
  EXPECT_TRUE(load.body->unitDetected);
  EXPECT_EQ(body->vertexCount(), 23752);
  EXPECT_EQ(body->triangleCount(), 47500);
  Vec3 lo, hi;
  bounds(*body, lo, hi);
  EXPECT_NEAR(lo.y(), 0.0, 1e-12);
  EXPECT_NEAR(hi.y(), 1.72, 0.005);
  EXPECT_GT(signedVolume(*body), 0.05);  // about 70 litres of person, outward
}

TEST(BodyImport, MakeHumanDecimetreQuadsAreDetectedAndStoodOnTheFloor) {
  const auto path = test::sharedBody("makehuman/base_body.obj");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared body missing: " << path;
  const BodyLoad load = loadBody(path);
  ASSERT_TRUE(load.body) << allMessages(load.diagnostics);
  EXPECT_FALSE(load.diagnostics.hasErrors());
  EXPECT_EQ(load.body->unit, LengthUnit::Decimetre);
  EXPECT_TRUE(load.body->unitDetected);
  EXPECT_EQ(load.body->mesh.vertexCount(), 13380);
  EXPECT_EQ(load.body->mesh.triangleCount(), 2 * 13378);  // quads split in two
  Vec3 lo, hi;
  bounds(load.body->mesh, lo, hi);
  EXPECT_NEAR(lo.y(), 0.0, 1e-12);
  EXPECT_NEAR(hi.y(), 1.666, 0.01 * 1.666);
}

TEST(BodyImport, ZUpBodyFacingMinusXIsTurnedBack) {
  SEAMSTER_REQUIRE_MEAN_ALL(body);
  // The same body in centimetres as a Z-up tool might save it, facing -X: a proper rotation
  // (x, y, z) -> 100 (-z, -x, y) puts the height along +Z and the front along -X.
  const auto path = writeObj(*body, "seamster_zup_body.obj",
                             [](const Vec3& p) { return Vec3(-100 * p.z(), -100 * p.x(), 100 * p.y()); });
  const BodyLoad load = loadBody(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(load.body) << allMessages(load.diagnostics);
  EXPECT_EQ(load.body->unit, LengthUnit::Centimetre);
  ASSERT_EQ(load.body->mesh.vertexCount(), body->vertexCount());
  double worst = 0.0;
  for (int v = 0; v < body->vertexCount(); ++v)
    worst = std::max(worst, (load.body->mesh.vertices[v] - body->vertices[v]).norm());
  EXPECT_LT(worst, 1e-6);
  EXPECT_NE(allMessages(load.diagnostics).find("turned the body upright"), std::string::npos);
}

TEST(BodyImport, UpsideDownBodyIsTurnedOver) {
  SEAMSTER_REQUIRE_MEAN_ALL(body);
  const auto path = writeObj(*body, "seamster_flipped_body.obj",
                             [](const Vec3& p) { return Vec3(-p.x(), -p.y(), p.z()); });
  const BodyLoad load = loadBody(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(load.body) << allMessages(load.diagnostics);
  double worst = 0.0;
  for (int v = 0; v < body->vertexCount(); ++v)
    worst = std::max(worst, (load.body->mesh.vertices[v] - body->vertices[v]).norm());
  EXPECT_LT(worst, 1e-6);
}

/// Writes a mesh as ASCII STL (every triangle with its own three vertices) or ASCII PLY (indexed).
std::filesystem::path writeStlAndPly(const TriMesh& mesh, const std::string& name, bool stl) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream out(path);
  out.precision(17);
  if (stl) {
    out << "solid body\n";
    for (const Triangle& t : mesh.triangles) {
      out << "facet normal 0 0 0\nouter loop\n";
      for (int v : t) {
        const Vec3& p = mesh.vertices[v];
        out << "vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
      }
      out << "endloop\nendfacet\n";
    }
    out << "endsolid body\n";
  } else {
    out << "ply\nformat ascii 1.0\nelement vertex " << mesh.vertexCount()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << mesh.triangleCount()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Vec3& p : mesh.vertices) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for (const Triangle& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  return path;
}

TEST(BodyImport, StlTrianglesAreWeldedIntoAClosedSurfaceAndPlyReads) {
  // A 170 cm slab: STL repeats each vertex for every triangle, so only welding closes it.
  const TriMesh slab = test::box(Vec3(-20, 0, -12.5), Vec3(20, 170, 12.5));
  for (bool stl : {true, false}) {
    const auto path = writeStlAndPly(slab, stl ? "seamster_slab.stl" : "seamster_slab.ply", stl);
    const BodyLoad load = loadBody(path);
    std::filesystem::remove(path);
    ASSERT_TRUE(load.body) << allMessages(load.diagnostics);
    EXPECT_FALSE(load.diagnostics.hasErrors());
    EXPECT_EQ(load.body->unit, LengthUnit::Centimetre);
    EXPECT_EQ(load.body->mesh.vertexCount(), 8) << (stl ? "stl" : "ply");
    EXPECT_EQ(load.body->mesh.triangleCount(), 12);
    EXPECT_NEAR(signedVolume(load.body->mesh), 0.4 * 1.7 * 0.25, 1e-9);
  }
}

TEST(BodyImport, BadFilesGiveClearErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"empty.obj", "the file is empty"},
      {"no_triangles.stl", "cannot read the file"},
      {"body.xyz", "unsupported body format '.xyz'"},
      {"open_box.obj", "not watertight: 1 hole(s) bounded by 4 open edge(s)"},
      {"fin.obj", "non-manifold edge"},
      {"cube_2m.obj", "not a standing body"},
      {"does_not_exist.obj", "no such file"},
  };
  for (const auto& [file, expected] : cases) {
    const BodyLoad load = loadBody(kBadBodies / file);
    EXPECT_FALSE(load.body.has_value()) << file;
    EXPECT_TRUE(load.diagnostics.hasErrors()) << file;
    EXPECT_NE(allMessages(load.diagnostics).find(expected), std::string::npos)
        << file << ": " << allMessages(load.diagnostics);
  }
}

}  // namespace
}  // namespace seamster
