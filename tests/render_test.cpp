// The renderer and `xquad render`'s pieces, checked against geometry: same pose same pixels, the body where it
// is, its front where its yaw says, PNG files that read back, and which logged row each video frame shows.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "render/png.h"
#include "render/render_run.h"
#include "render/renderer.h"
#include "config/input_error.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 200, kH = 160;

struct Centroid {
  double x = 0, y = 0;
  long n = 0;
};

template <class Pred>
Centroid CentroidOf(const Image& img, Pred pred) {
  Centroid c;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.Pixel(x, y);
      if (pred(p[0], p[1], p[2])) {
        c.x += x;
        c.y += y;
        ++c.n;
      }
    }
  }
  if (c.n > 0) c.x /= static_cast<double>(c.n), c.y /= static_cast<double>(c.n);
  return c;
}

// The body's colours are saturated; sky, ground and grid are near-grey.
bool Saturated(int r, int g, int b) { return std::max({r, g, b}) - std::min({r, g, b}) > 60; }
// The front arms' red.
bool FrontRed(int r, int g, int b) { return r > 150 && g < 90 && b < 90; }

// Angle of a pixel position about the image centre, counter-clockwise on screen from the +x (right) axis [deg].
double ScreenAngleDeg(const Centroid& c, const Image& img) {
  return std::atan2(-(c.y - (img.height - 1) / 2.0), c.x - (img.width - 1) / 2.0) * 180.0 / M_PI;
}

RenderPose LevelAtOrigin() {
  RenderPose p;
  p.w_radps = {900, 900, 900, 900};
  return p;
}

TEST(RenderTest, SamePoseGivesTheSamePixels) {
  RenderScene scene;
  scene.hover_radps = 900;
  RenderPose pose = LevelAtOrigin();
  pose.attitude = {0.2, -0.1, 0.5};
  pose.dist_N = 0.15;
  pose.progress = 0.3;
  Image a, b, c;
  {
    Renderer r(kW, kH);
    a = r.Render(scene, pose);
    b = r.Render(scene, pose);
  }
  Renderer r2(kW, kH);
  c = r2.Render(scene, pose);
  ASSERT_EQ(a.rgb.size(), static_cast<size_t>(kW * kH * 3));
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.rgb, c.rgb);
}

TEST(RenderTest, LevelBodyAtTheOriginIsAtTheImageCentreSeenFromAbove) {
  Renderer r(kW, kH);
  const Image img = r.Render(RenderScene{}, LevelAtOrigin(), CameraView::kTopDown);
  const Centroid body = CentroidOf(img, Saturated);
  ASSERT_GT(body.n, kW * kH / 50) << "blank image";
  EXPECT_NEAR(body.x, (kW - 1) / 2.0, 0.05 * kW);
  EXPECT_NEAR(body.y, (kH - 1) / 2.0, 0.08 * kH);  // the disturbance marker sits off-centre on +y
  // The chase view is not blank either: the body is there, in the middle half of the picture.
  const Image chase = r.Render(RenderScene{}, LevelAtOrigin());
  const Centroid seen = CentroidOf(chase, Saturated);
  ASSERT_GT(seen.n, kW * kH / 100);
  EXPECT_GT(seen.x, kW * 0.25);
  EXPECT_LT(seen.x, kW * 0.75);
  EXPECT_GT(seen.y, kH * 0.25);
  EXPECT_LT(seen.y, kH * 0.75);
}

TEST(RenderTest, FrontArmsPointUpInTheTopViewAndTurnWithYaw) {
  Renderer r(kW, kH);
  const Image level = r.Render(RenderScene{}, LevelAtOrigin(), CameraView::kTopDown);
  const Centroid front = CentroidOf(level, FrontRed);
  ASSERT_GT(front.n, 20);
  EXPECT_NEAR(ScreenAngleDeg(front, level), 90.0, 10.0);  // body +x is the top of the top view

  RenderPose yawed = LevelAtOrigin();
  yawed.attitude.yaw_rad = M_PI / 2;
  const Image turned = r.Render(RenderScene{}, yawed, CameraView::kTopDown);
  const Centroid front2 = CentroidOf(turned, FrontRed);
  ASSERT_GT(front2.n, 20);
  double turn = ScreenAngleDeg(front2, turned) - ScreenAngleDeg(front, level);
  if (turn < -180) turn += 360;
  EXPECT_NEAR(turn, 90.0, 10.0);  // yaw is counter-clockwise seen from above
  const double r1 = std::hypot(front.x - (kW - 1) / 2.0, front.y - (kH - 1) / 2.0);
  const double r2 = std::hypot(front2.x - (kW - 1) / 2.0, front2.y - (kH - 1) / 2.0);
  EXPECT_NEAR(r2, r1, 0.15 * r1);
}

TEST(RenderTest, RollChangesTheImage) {
  Renderer r(kW, kH);
  const Image level = r.Render(RenderScene{}, LevelAtOrigin());
  RenderPose rolled = LevelAtOrigin();
  rolled.attitude.roll_rad = 0.3;
  const Image tilted = r.Render(RenderScene{}, rolled);
  long differing = 0;
  for (size_t i = 0; i < level.rgb.size(); i += 3) {
    differing +=
        level.rgb[i] != tilted.rgb[i] || level.rgb[i + 1] != tilted.rgb[i + 1] || level.rgb[i + 2] != tilted.rgb[i + 2];
  }
  EXPECT_GT(differing, kW * kH / 100);
  // Seen from above, a roll about +x moves the body's left (+y, the image's left) side up: the side still
  // projects, but the front arms stay on the top half.
  const Image top = r.Render(RenderScene{}, rolled, CameraView::kTopDown);
  EXPECT_NE(top.rgb, r.Render(RenderScene{}, LevelAtOrigin(), CameraView::kTopDown).rgb);
  EXPECT_NEAR(ScreenAngleDeg(CentroidOf(top, FrontRed), top), 90.0, 12.0);
}

TEST(RenderTest, PngReadsBackWithTheSameSizeAndPixels) {
  Renderer r(kW, kH);
  RenderPose pose = LevelAtOrigin();
  pose.attitude = {0.1, 0.2, -0.7};
  pose.dist_N = -0.1;
  const Image img = r.Render(RenderScene{}, pose);
  const fs::path path = fs::temp_directory_path() / ("render_test_" + std::to_string(::getpid()) + ".png");
  WritePng(path.string(), img);
  const Image back = ReadPng(path.string());
  fs::remove(path);
  EXPECT_EQ(back.width, kW);
  EXPECT_EQ(back.height, kH);
  EXPECT_EQ(back.rgb, img.rgb);
}

TEST(RenderTest, FramesOfAOneSecondRunAtTenFps) {
  // 1 ms steps, t accumulated as the step loop does; 1001 rows from t = 0 to 1.
  std::vector<double> t;
  double acc = 0;
  for (int i = 0; i <= 1000; ++i, acc += 0.001) t.push_back(acc);
  const std::vector<size_t> rows = FrameRows(t, 10.0);
  // 11 frames: every t = k/10 inside the logged [0, 1] s, both ends included, so the last state is shown.
  ASSERT_EQ(rows.size(), 11u);
  for (size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(rows[k], 100 * k) << "frame " << k;
}

TEST(RenderTest, FramePicksTheNearestRow) {
  const std::vector<double> t = {0.0, 0.03, 0.06, 0.09, 0.12, 0.15, 0.18, 0.21};
  const std::vector<size_t> rows = FrameRows(t, 10.0);  // t = 0, 0.1, 0.2
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], 0u);
  EXPECT_EQ(rows[1], 3u);  // 0.09 is nearer 0.1 than 0.12
  EXPECT_EQ(rows[2], 7u);  // 0.21 is nearer 0.2 than 0.18
  // A diverged run stopping at 0.25 s: frames only inside what was logged.
  EXPECT_EQ(FrameRows({0.0, 0.25}, 10.0).size(), 3u);
  EXPECT_TRUE(FrameRows({}, 10.0).empty());
}

class RenderRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("render_run_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "summary.json")
        << R"({"scenario": {"model": {"arm_m": 0.27}, "disturbance": {"offset_m": [0.0, 0.19]}}})";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string ErrorOf(const RenderOptions& opt) {
    try {
      RenderRun(opt, nullptr);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(RenderRunTest, BadInputIsAnInputErrorNamingTheFile) {
  RenderOptions opt;
  opt.run_dir = dir_.string();
  const std::string csv = (dir_ / "timeseries.csv").string();
  EXPECT_EQ(ErrorOf(opt).rfind("error: " + csv + ": ", 0), 0u) << ErrorOf(opt);  // no timeseries.csv

  std::ofstream(dir_ / "timeseries.csv") << "t_s,roll_rad,pitch_rad,yaw_rad,x_m,y_m\n0,0,0,0,0,0\n";
  EXPECT_EQ(ErrorOf(opt), "error: " + csv + ": missing column 'z_m'");

  std::ofstream(dir_ / "timeseries.csv")
      << "t_s,roll_rad,pitch_rad,yaw_rad,x_m,y_m,z_m,w1_radps,w2_radps,w3_radps,w4_radps,dist_N\n"
         "0,0,0,0,0,0,0,900,900,900,900,0\n0.1,0.1,0,0,0,0,0,900,900,900,900,0.2\n";
  EXPECT_EQ(LoadRun(dir_.string()).poses.size(), 2u);
  opt.fps = 0;
  EXPECT_EQ(ErrorOf(opt).rfind("error: --fps: ", 0), 0u);
  opt.fps = 10;
  opt.width = 161;
  EXPECT_EQ(ErrorOf(opt).rfind("error: --width: ", 0), 0u);
  EXPECT_FALSE(fs::exists(dir_ / "video.mp4"));
  EXPECT_FALSE(fs::exists(dir_ / "frames"));
}

}  // namespace
}  // namespace xquad
