// The renderer draws what is there, where the camera says, nearest surface first: silhouettes against
// projected bounds, depth order, hidden seams, distinct panel colours, determinism.
#include <gtest/gtest.h>

#include "render_fixtures.h"
#include "seamster/io/body_import.h"
#include "seamster/render/camera.h"
#include "seamster/render/render_scene.h"

namespace seamster {
namespace {

using test::addQuad;
using test::box;
using test::colourDistanceSq;
using test::drawnBox;
using test::flatBackdrop;
using test::projectedBox;

const TriMesh* meanAllBody() {
  static const BodyLoad load =
      loadBody(std::filesystem::path(SEAMSTER_SHARED_DATA) / "bodies/garmentcode/mean_all.obj");
  return load.body ? &load.body->mesh : nullptr;
}

void expectSilhouetteMatchesProjection(const TriMesh& mesh, View view, int width, int height, bool orthographic) {
  RenderScene scene;
  scene.body = mesh;
  Framing framing;
  framing.orthographic = orthographic;
  const Camera camera = frameView(view, scene.body.vertices, width, height, framing);
  const RenderOptions options = flatBackdrop();
  const Image image = renderScene(scene, camera, options);
  ASSERT_EQ(image.width, width);
  ASSERT_EQ(image.height, height);
  const test::PixelBox drawn = drawnBox(image, options.backgroundTop);
  const test::PixelBox expected = projectedBox(camera, scene.body.vertices);
  SCOPED_TRACE(std::string(toString(view)) + (orthographic ? " orthographic" : " perspective"));
  ASSERT_FALSE(drawn.empty());
  EXPECT_NEAR(drawn.minX, expected.minX, 2);
  EXPECT_NEAR(drawn.maxX, expected.maxX, 2);
  EXPECT_NEAR(drawn.minY, expected.minY, 2);
  EXPECT_NEAR(drawn.maxY, expected.maxY, 2);
  // Framing: the projection is centred with the default 5 % margin on the tighter side.
  EXPECT_NEAR(0.5 * (expected.minX + expected.maxX), 0.5 * width, 1.5);
  EXPECT_NEAR(0.5 * (expected.minY + expected.maxY), 0.5 * height, 1.5);
  const double fill =
      std::max((expected.maxX - expected.minX + 1.0) / width, (expected.maxY - expected.minY + 1.0) / height);
  EXPECT_NEAR(fill, 0.9, 0.01);
}

TEST(RenderScene, BoxSilhouetteMatchesItsProjectedBoundsInEveryView) {
  const TriMesh mesh = box(Vec3(-0.2, 0.0, -0.15), Vec3(0.25, 1.6, 0.1));
  for (View view : {View::Front, View::Side, View::Back, View::ThreeQuarter})
    for (bool orthographic : {false, true}) expectSilhouetteMatchesProjection(mesh, view, 200, 280, orthographic);
}

TEST(RenderScene, PictureDoesNotDependOnUnitsOrWhereTheSceneIs) {
  // Framing adapts to the scene's size and position, and projection happens relative to the eye in double
  // precision, so a body in millimetres or ten kilometres from the origin renders the same silhouette.
  const TriMesh metres = box(Vec3(-0.2, 0.0, -0.15), Vec3(0.25, 1.6, 0.1));
  const RenderOptions options = flatBackdrop();
  const auto silhouette = [&](const Vec3& offset, double scale) {
    RenderScene scene;
    scene.body = metres;
    for (Vec3& v : scene.body.vertices) v = scale * v + offset;
    return drawnBox(renderScene(scene, frameView(View::ThreeQuarter, scene.body.vertices, 120, 160), options),
                    options.backgroundTop);
  };
  const test::PixelBox reference = silhouette(Vec3::Zero(), 1.0);
  for (const auto& [offset, scale] : {std::pair<Vec3, double>{Vec3::Zero(), 1000.0}, {Vec3(1e4, -3e3, 7e3), 1.0}}) {
    const test::PixelBox moved = silhouette(offset, scale);
    EXPECT_NEAR(moved.minX, reference.minX, 1);
    EXPECT_NEAR(moved.maxX, reference.maxX, 1);
    EXPECT_NEAR(moved.minY, reference.minY, 1);
    EXPECT_NEAR(moved.maxY, reference.maxY, 1);
  }
}

TEST(RenderScene, BodySilhouetteMatchesItsProjectedBounds) {
  const TriMesh* body = meanAllBody();
  if (!body) GTEST_SKIP() << "shared body missing under " << SEAMSTER_SHARED_DATA;
  for (View view : {View::Front, View::Side, View::Back, View::ThreeQuarter})
    expectSilhouetteMatchesProjection(*body, view, 300, 420, false);
}

TEST(RenderScene, BodySideViewShowsAFigureTallerThanWide) {
  const TriMesh* body = meanAllBody();
  if (!body) GTEST_SKIP() << "shared body missing under " << SEAMSTER_SHARED_DATA;
  RenderScene scene;
  scene.body = *body;
  const RenderOptions options = flatBackdrop();
  const Camera camera = frameView(View::Side, scene.body.vertices, 300, 420);
  const test::PixelBox drawn = drawnBox(renderScene(scene, camera, options), options.backgroundTop);
  // Seen from the side the A-pose arms hang within the body's depth: the figure fills the height
  // (90 % of 420 px) and is less than a third as deep as it is tall.
  EXPECT_NEAR(drawn.maxY - drawn.minY + 1, 0.9 * 420, 3);
  EXPECT_LT(drawn.maxX - drawn.minX + 1, 0.33 * 0.9 * 420);
}

/// Two overlapping quads, one near (panel 0) and one far (panel 1), in either drawing order.
RenderScene overlappingQuads(bool nearFirst, bool withNear = true, bool withFar = true) {
  RenderScene scene;
  const auto near = [&] {
    addQuad(scene.garment, -0.3, 0.1, -0.3, 0.1, 0.2);
    scene.garmentPanel.resize(scene.garment.vertices.size(), 0);
  };
  const auto far = [&] {
    addQuad(scene.garment, -0.1, 0.3, -0.1, 0.3, -0.2);
    scene.garmentPanel.resize(scene.garment.vertices.size(), 1);
  };
  if (nearFirst) {
    if (withNear) near();
    if (withFar) far();
  } else {
    if (withFar) far();
    if (withNear) near();
  }
  return scene;
}

TEST(RenderScene, NearTriangleHidesFarOneWhateverTheDrawingOrder) {
  const std::vector<Vec3> frame = {Vec3(-0.4, -0.4, 0.2), Vec3(0.4, 0.4, -0.2)};
  const Camera camera = frameView(View::Front, frame, 100, 100);
  const RenderOptions options = flatBackdrop();
  const Image nearOnly = renderScene(overlappingQuads(true, true, false), camera, options);
  const Image farOnly = renderScene(overlappingQuads(true, false, true), camera, options);
  const Vec3 overlap = camera.project(Vec3(0.0, 0.0, 0.2));
  const int x = static_cast<int>(overlap.x()), y = static_cast<int>(overlap.y());
  ASSERT_FALSE(nearOnly.at(x, y) == farOnly.at(x, y));
  for (bool nearFirst : {true, false}) {
    const Image both = renderScene(overlappingQuads(nearFirst), camera, options);
    EXPECT_EQ(both.at(x, y), nearOnly.at(x, y)) << "near quad drawn " << (nearFirst ? "first" : "last");
    // Where only the far quad lies, it shows.
    const Vec3 farPart = camera.project(Vec3(0.25, 0.25, -0.2));
    EXPECT_EQ(both.at(static_cast<int>(farPart.x()), static_cast<int>(farPart.y())),
              farOnly.at(static_cast<int>(farPart.x()), static_cast<int>(farPart.y())));
  }
}

TEST(RenderScene, BodyHidesTheGarmentBehindIt) {
  RenderScene scene;
  scene.body = box(Vec3(-0.2, -0.2, -0.1), Vec3(0.2, 0.2, 0.1));
  addQuad(scene.garment, -0.1, 0.1, -0.1, 0.1, -0.15);  // behind the box
  scene.garmentPanel.assign(4, 0);
  const Camera camera = frameView(View::Front, scenePoints(scene), 80, 80);
  const RenderOptions options = flatBackdrop();
  const Image withGarment = renderScene(scene, camera, options);
  scene.garment = {};
  EXPECT_EQ(withGarment, renderScene(scene, camera, options));
}

TEST(RenderScene, PaletteColoursAreDistinctFromEachOtherTheBodyAndTheSeams) {
  const RenderOptions options;
  for (int i = 0; i < panelPaletteSize(); ++i) {
    for (int j = 0; j < i; ++j)
      EXPECT_GE(colourDistanceSq(panelColour(i), panelColour(j)), 62 * 62) << "panels " << i << " and " << j;
    EXPECT_GE(colourDistanceSq(panelColour(i), options.bodyColour), 65 * 65) << "panel " << i << " and the body";
    EXPECT_GE(colourDistanceSq(panelColour(i), options.seamColour), 130 * 130) << "panel " << i << " and the seams";
  }
  EXPECT_EQ(panelColour(panelPaletteSize() + 2), panelColour(2));
}

TEST(RenderScene, EachPanelIsDrawnInItsOwnPaletteColour) {
  const int panels = panelPaletteSize();
  RenderScene scene;
  for (int p = 0; p < panels; ++p) {
    addQuad(scene.garment, 0.1 * p, 0.1 * p + 0.08, 0.0, 0.3, 0.0);
    scene.garmentPanel.resize(scene.garment.vertices.size(), p);
  }
  const Camera camera = frameView(View::Front, scenePoints(scene), 400, 120);
  const Image image = renderScene(scene, camera, flatBackdrop());
  for (int p = 0; p < panels; ++p) {
    const Vec3 centre = camera.project(Vec3(0.1 * p + 0.04, 0.15, 0.0));
    const Rgb8 drawn = image.at(static_cast<int>(centre.x()), static_cast<int>(centre.y()));
    // Shading scales the colour; the nearest palette entry is still the panel's own.
    int nearest = 0;
    for (int q = 1; q < panels; ++q)
      if (colourDistanceSq(drawn, panelColour(q)) < colourDistanceSq(drawn, panelColour(nearest))) nearest = q;
    EXPECT_EQ(nearest, p);
  }
}

TEST(RenderScene, SeamsShowOnTheSurfaceAndHideBehindIt) {
  RenderScene scene;
  addQuad(scene.garment, -0.3, 0.3, -0.3, 0.3, 0.0);
  scene.garmentPanel.assign(4, 0);
  const Camera camera = frameView(View::Front, scene.garment.vertices, 120, 120);
  RenderOptions options = flatBackdrop();
  const Image plain = renderScene(scene, camera, options);

  scene.seamLines = {{Vec3(-0.2, 0.1, 0.0), Vec3(0.2, 0.1, 0.0)}};  // on the front of the quad
  const Image visible = renderScene(scene, camera, options);
  const Vec3 onSeam = camera.project(Vec3(0.0, 0.1, 0.0));
  EXPECT_LT(
      colourDistanceSq(visible.at(static_cast<int>(onSeam.x()), static_cast<int>(onSeam.y())), options.seamColour),
      40 * 40);

  scene.seamLines = {{Vec3(-0.2, 0.1, -0.05), Vec3(0.2, 0.1, -0.05)}};  // 5 cm behind it
  EXPECT_EQ(renderScene(scene, camera, options), plain);

  // A line reaching a kilometre past the picture on both sides is drawn where it crosses the picture.
  scene.seamLines = {{Vec3(-1000.0, -0.1, 0.0), Vec3(1000.0, -0.1, 0.0)}};
  const Image crossing = renderScene(scene, camera, options);
  const int row = static_cast<int>(camera.project(Vec3(0.0, -0.1, 0.0)).y());
  for (int x = 0; x < crossing.width; ++x)
    ASSERT_LT(colourDistanceSq(crossing.at(x, row), options.seamColour), 60 * 60) << "column " << x;
}

TEST(RenderScene, WireframeDarkensTheGarmentEdgesOnly) {
  RenderScene scene;
  addQuad(scene.garment, -0.3, 0.3, -0.3, 0.3, 0.0);
  scene.garmentPanel.assign(4, 0);
  const Camera camera = frameView(View::Front, scene.garment.vertices, 120, 120);
  RenderOptions options = flatBackdrop();
  const Image plain = renderScene(scene, camera, options);
  options.wireframe = true;
  const Image wired = renderScene(scene, camera, options);
  // Along a row through the diagonal edge the wired picture is darker; away from every edge it is unchanged.
  const int row = static_cast<int>(camera.project(Vec3(0.1, 0.1, 0.0)).y());
  int plainSum = 0, wiredSum = 0;
  for (int x = 0; x < plain.width; ++x) plainSum += plain.at(x, row).g, wiredSum += wired.at(x, row).g;
  EXPECT_LT(wiredSum, plainSum - 50);
  const Vec3 offEdges = camera.project(Vec3(0.15, -0.1, 0.0));
  EXPECT_EQ(wired.at(static_cast<int>(offEdges.x()), static_cast<int>(offEdges.y())),
            plain.at(static_cast<int>(offEdges.x()), static_cast<int>(offEdges.y())));
}

TEST(RenderScene, RenderingIsDeterministic) {
  RenderScene scene = overlappingQuads(true);
  scene.body = box(Vec3(-0.2, -0.2, -0.4), Vec3(0.2, 0.2, -0.3));
  scene.seamLines = {{Vec3(-0.3, -0.3, 0.2), Vec3(0.1, 0.1, 0.2)}};
  const Camera camera = frameView(View::ThreeQuarter, scenePoints(scene), 90, 70);
  EXPECT_EQ(renderScene(scene, camera), renderScene(scene, camera));
}

TEST(RenderScene, DegenerateInputDrawsNothingAndDoesNotCrash) {
  RenderScene scene;
  addQuad(scene.garment, 0.0, 0.0, 0.0, 0.3, 0.0);  // zero width
  scene.garment.triangles.push_back({0, 1, 99});    // index out of range: the garment is skipped
  scene.body = box(Vec3(-0.1, -0.1, -0.1), Vec3(0.1, 0.1, 0.1));
  scene.body.vertices[0] = Vec3(std::nan(""), 0.0, 0.0);  // NaN corner: its triangles cover nothing
  const Camera camera = frameView(View::Front, {Vec3(-0.5, -0.5, 0), Vec3(0.5, 0.5, 0)}, 50, 50);
  const Image image = renderScene(scene, camera, flatBackdrop());
  EXPECT_EQ(image.width, 50);
  Camera empty = camera;
  empty.width = 0;
  EXPECT_EQ(renderScene(scene, empty).width, 0);
}

}  // namespace
}  // namespace seamster
