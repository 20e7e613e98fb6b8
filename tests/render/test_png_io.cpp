// PNG files round-trip pixel for pixel; missing, foreign and unwritable files give messages, not crashes.
#include <gtest/gtest.h>

#include <fstream>

#include "render_fixtures.h"
#include "seamster/render/png_io.h"

namespace seamster {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "seamster_test_render";
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(PngIo, RenderedPictureRoundTripsPixelForPixel) {
  RenderScene scene;
  scene.body = test::box(Vec3(-0.2, 0.0, -0.1), Vec3(0.2, 1.0, 0.1));
  test::addQuad(scene.garment, -0.25, 0.25, 0.3, 0.8, 0.15);
  scene.garmentPanel.assign(4, 3);
  scene.seamLines = {{Vec3(-0.25, 0.5, 0.15), Vec3(0.25, 0.5, 0.15)}};
  const Image image = renderScene(scene, frameView(View::ThreeQuarter, scenePoints(scene), 123, 77));
  const std::filesystem::path file = scratch("round_trip.png");
  std::string error;
  ASSERT_TRUE(writePng(image, file, error)) << error;
  const std::optional<Image> back = readPng(file, error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->width, 123);
  EXPECT_EQ(back->height, 77);
  EXPECT_TRUE(*back == image);
}

TEST(PngIo, MissingAndForeignFilesAreReportedNotRead) {
  std::string error;
  EXPECT_FALSE(readPng(scratch("does_not_exist.png"), error));
  EXPECT_EQ(error, "no such file");
  const std::filesystem::path text = scratch("not_a.png");
  std::ofstream(text) << "this is not a PNG\n";
  error.clear();
  EXPECT_FALSE(readPng(text, error));
  EXPECT_NE(error.find("not a readable PNG"), std::string::npos) << error;
}

TEST(PngIo, EmptyPicturesAndUnwritablePathsAreRefused) {
  std::string error;
  EXPECT_FALSE(writePng(Image(), scratch("empty.png"), error));
  EXPECT_EQ(error, "cannot write an empty picture");
  error.clear();
  EXPECT_FALSE(writePng(Image(4, 4), scratch("no_such_dir") / "deeper" / "x.png", error));
  EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace seamster
