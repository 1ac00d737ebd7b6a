// The renderer and `xquad render`'s pieces, checked against geometry: same pose same pixels, the body where it
// is, its front where its yaw says, a slung sphere where the log puts it, PNG files that read back, and which logged
// row each video frame shows.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/input_error.h"
#include "model/airframe.h"
#include "render/png.h"
#include "render/render_run.h"
#include "render/renderer.h"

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

// A level pose at the origin with `n` rotors at 900 rad/s.
RenderPose LevelAtOrigin(int n = 4) {
  RenderPose p;
  p.w_radps.assign(static_cast<size_t>(n), 900.0);
  return p;
}

// The scene of a layout built by the model (the rotors a run's summary.json lists).
RenderScene SceneOf(Layout layout) {
  Airframe a;
  a.layout = layout;
  RenderScene scene;
  scene.rotors.clear();
  for (const Rotor& r : Rotors(a)) scene.rotors.push_back({r.p_BR_B, r.spin > 0.0});
  return scene;
}

// Counter-clockwise rotor discs' blue, over whatever is beneath them.
bool CcwBlue(int r, int g, int b) { return b > r + 60 && b > g + 30; }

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
  const Image img = r.Render(RenderScene{}, LevelAtOrigin(), CameraView::kTop);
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
  const Image level = r.Render(RenderScene{}, LevelAtOrigin(), CameraView::kTop);
  const Centroid front = CentroidOf(level, FrontRed);
  ASSERT_GT(front.n, 20);
  EXPECT_NEAR(ScreenAngleDeg(front, level), 90.0, 10.0);  // body +x is the top of the top view

  RenderPose yawed = LevelAtOrigin();
  yawed.attitude.yaw_rad = M_PI / 2;
  const Image turned = r.Render(RenderScene{}, yawed, CameraView::kTop);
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
  const Image top = r.Render(RenderScene{}, rolled, CameraView::kTop);
  EXPECT_NE(top.rgb, r.Render(RenderScene{}, LevelAtOrigin(), CameraView::kTop).rgb);
  EXPECT_NEAR(ScreenAngleDeg(CentroidOf(top, FrontRed), top), 90.0, 12.0);
}

TEST(RenderTest, DefaultSceneIsTheX4LayoutOfTheModel) {
  const RenderScene x4 = SceneOf(Layout::kX4);
  const RenderScene def;
  ASSERT_EQ(def.rotors.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(def.rotors[i].p_BR_B, x4.rotors[i].p_BR_B) << "rotor " << i + 1;
    EXPECT_EQ(def.rotors[i].ccw, x4.rotors[i].ccw) << "rotor " << i + 1;
  }
}

TEST(RenderTest, Hex6DrawsThreeCounterClockwiseDiscsWhereX4DrawsTwo) {
  Renderer r(kW, kH);
  const Image x4 = r.Render(SceneOf(Layout::kX4), LevelAtOrigin(4), CameraView::kTop);
  const Image hex6 = r.Render(SceneOf(Layout::kHex6), LevelAtOrigin(6), CameraView::kTop);
  EXPECT_NE(x4.rgb, hex6.rgb);
  // Same arm and disc radius (0.12 m: neighbouring hex6 hubs are 0.27 m apart), so the blue area scales with
  // the number of counter-clockwise rotors, 3 / 2; 10% allows for the arms and motors under the discs.
  const double blue_x4 = static_cast<double>(CentroidOf(x4, CcwBlue).n);
  const double blue_hex6 = static_cast<double>(CentroidOf(hex6, CcwBlue).n);
  ASSERT_GT(blue_x4, 50.0);
  EXPECT_NEAR(blue_hex6 / blue_x4, 1.5, 0.1 * 1.5);
  // A plus frame's front arm is alone on +x: its red lies on the image's vertical centre line, above the hub.
  const Image plus = r.Render(SceneOf(Layout::kPlus4), LevelAtOrigin(4), CameraView::kTop);
  const Centroid front = CentroidOf(plus, FrontRed);
  ASSERT_GT(front.n, 10);
  EXPECT_NEAR(ScreenAngleDeg(front, plus), 90.0, 3.0);
}

// A slung sphere's brown, lit from dark to bright; not the grey sky and ground, nor the airframe's colours.
bool SphereBrown(int r, int g, int b) { return r > g + 10 && g > b + 8 && r - b > 25 && r < 150; }
bool GhostPurple(int r, int g, int b) { return r > g + 40 && b > g + 40; }

// A level airframe at the origin with a sphere of 4 cm hanging from a joint 5 cm below its centre.
RenderScene SlungScene() {
  RenderScene scene;
  scene.has_point_force = false;  // no orange arrow near the sphere
  scene.has_slung = true;
  scene.slung_attach_m = {0.0, 0.0, -0.05};
  scene.slung_radius_m = 0.04;
  scene.slung_reach_m = 0.05 + 0.45 + 0.04;
  scene.ground_z_m = -1.0;  // below the sphere, as the reader puts it
  return scene;
}

// Pixels matching `pred` within `half` px of (x, y), and their centroid.
template <class Pred>
Centroid CentroidNear(const Image& img, double x, double y, int half, Pred pred) {
  Centroid c;
  for (int py = std::max(0, static_cast<int>(y) - half); py <= std::min(img.height - 1, static_cast<int>(y) + half);
       ++py) {
    for (int px = std::max(0, static_cast<int>(x) - half); px <= std::min(img.width - 1, static_cast<int>(x) + half);
         ++px) {
      const uint8_t* p = img.Pixel(px, py);
      if (pred(p[0], p[1], p[2])) c.x += px, c.y += py, ++c.n;
    }
  }
  if (c.n > 0) c.x /= static_cast<double>(c.n), c.y /= static_cast<double>(c.n);
  return c;
}

// The rod starts at the joint, which turns with the airframe: p + R_WB a. Rolled by +90° (about x), a body point
// below the centre, a = (0, 0, -0.05), is at +y; yawed by +90°, a forward one, (0.1, 0, 0), is at +y too. Exact but
// for cos(π/2) ≈ 6e-17 times 0.1 m: 1e-12 m leaves four orders of margin.
TEST(RenderTest, SlungJointTurnsWithTheAirframe) {
  RenderScene scene;
  RenderPose pose;
  pose.p_W = {1.0, 2.0, 3.0};
  scene.slung_attach_m = {0.0, 0.0, -0.05};
  pose.attitude = {M_PI / 2, 0.0, 0.0};
  EXPECT_LT((SlungJoint_W(scene, pose) - Eigen::Vector3d(1.0, 2.05, 3.0)).norm(), 1e-12);
  scene.slung_attach_m = {0.1, 0.0, 0.0};
  pose.attitude = {0.0, 0.0, M_PI / 2};
  EXPECT_LT((SlungJoint_W(scene, pose) - Eigen::Vector3d(1.0, 2.1, 3.0)).norm(), 1e-12);
}

TEST(RenderTest, SlungSphereIsDrawnWhereTheLogPutsIt) {
  // The fixed camera does not follow: where a world point lands does not depend on the pose or the scene.
  const CameraMatrices cam = CameraFor(CameraView::kFixed, Eigen::Vector3d::Zero(), static_cast<double>(kW) / kH);
  const RenderScene scene = SlungScene();
  RenderScene bare = scene;
  bare.has_slung = false;
  Renderer r(kW, kH);
  for (const Eigen::Vector3d& p_BS_W : {Eigen::Vector3d(-0.25, -0.3, -0.3), Eigen::Vector3d(-0.2, 0.35, -0.25)}) {
    SCOPED_TRACE(p_BS_W.transpose());
    RenderPose pose = LevelAtOrigin();
    pose.p_BS_W = p_BS_W;
    double x = 0, y = 0;
    ASSERT_TRUE(ProjectToPixel(cam, p_BS_W, kW, kH, &x, &y));
    // The sphere is 1.7 m from the camera, whose focal length is 80 px / tan 20° = 220 px: about 5 px in radius.
    const Image with = r.Render(scene, pose, CameraView::kFixed);
    const Image without = r.Render(bare, pose, CameraView::kFixed);
    const Centroid sphere = CentroidNear(with, x, y, 8, SphereBrown);
    EXPECT_GT(sphere.n, 30);  // of the disc's ~80 px, those lit within the colour test
    EXPECT_EQ(CentroidNear(without, x, y, 8, SphereBrown).n, 0);
    // Centred on the projected centre to within a px or so (the lit side is brighter, not bigger): 2 px.
    EXPECT_NEAR(sphere.x, x, 2.0);
    EXPECT_NEAR(sphere.y, y, 2.0);
    // The rod: darker than the ground where a point of it three quarters of the way down projects, clear of the
    // airframe (it is about 1 px wide).
    const Eigen::Vector3d point = 0.25 * Eigen::Vector3d(0.0, 0.0, -0.05) + 0.75 * p_BS_W;
    ASSERT_TRUE(ProjectToPixel(cam, point, kW, kH, &x, &y));
    const auto dark = [](int red, int green, int blue) { return red + green + blue < 3 * 150; };
    EXPECT_GT(CentroidNear(with, x, y, 1, dark).n, 0);
    EXPECT_EQ(CentroidNear(without, x, y, 1, dark).n, 0);
  }
}

TEST(RenderTest, AGhostsSlungSphereIsPurple) {
  RenderScene bare = SlungScene();
  bare.has_slung = false;
  const RenderScene ghost = SlungScene();
  RenderPose pose = LevelAtOrigin();
  pose.p_BS_W = Eigen::Vector3d(-0.25, -0.3, -0.3);
  FrameExtras extras;
  extras.ghost_scene = &ghost;
  extras.ghost_pose = &pose;
  double x = 0, y = 0;
  ASSERT_TRUE(ProjectToPixel(CameraFor(CameraView::kFixed, Eigen::Vector3d::Zero(), static_cast<double>(kW) / kH),
                             pose.p_BS_W, kW, kH, &x, &y));
  Renderer r(kW, kH);
  const Image with = r.Render(bare, pose, CameraView::kFixed, extras);
  extras.ghost_scene = &bare;
  const Image without = r.Render(bare, pose, CameraView::kFixed, extras);
  EXPECT_GT(CentroidNear(with, x, y, 8, GhostPurple).n, 20);
  EXPECT_EQ(CentroidNear(without, x, y, 8, GhostPurple).n, 0);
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
  void WriteSummary(const std::string& json) { std::ofstream(dir_ / "summary.json") << json; }
  void WriteCsv(const std::string& text) { std::ofstream(dir_ / "timeseries.csv") << text; }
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
