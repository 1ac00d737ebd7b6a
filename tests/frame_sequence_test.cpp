// What a video frame shows beside the airframe, checked on real run folders: the chase camera keeps a drifting
// airframe in the picture, the HUD's text and strip are there only with the HUD, a ghost run changes the
// picture, arrows stay in frame with round scales, wind and payload are drawn when the log has them.

#include "render/frame_sequence.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "config/input_error.h"
#include "io/csv.h"
#include "io/summary.h"
#include "render/camera.h"
#include "io/run_log.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 200, kH = 160;

// A run folder of the paper's sine case with `sets`, written as `xquad run` writes it, read back for drawing.
class RunFolder {
 public:
  explicit RunFolder(const std::vector<Override>& sets, const std::string& scenario = "paper/sine.yaml") {
    static int count = 0;
    dir_ = fs::temp_directory_path() /
           ("frame_sequence_test_" + std::to_string(::getpid()) + "_" + std::to_string(count++));
    fs::create_directories(dir_);
    const Scenario s = LoadScenario(std::string(XQUAD_SOURCE_DIR) + "/scenarios/" + scenario, sets);
    CsvWriter csv((dir_ / "timeseries.csv").string());
    const RunResult r = Simulate(s, &csv);
    csv.Close();
    WriteJsonFile((dir_ / "summary.json").string(), SummaryJson(s, r));
    log_ = LoadRun(dir_.string());
  }
  ~RunFolder() { fs::remove_all(dir_); }
  const RunLog& log() const { return log_; }

 private:
  fs::path dir_;
  RunLog log_;
};

// The sine case with translation free: under attitude-only PD the airframe drifts sideways, metres in seconds.
const std::vector<Override> kFree = {{"physics.translation", "free"}, {"duration_s", "6"}};

template <class Pred>
long Count(const Image& img, int x0, int y0, int x1, int y1, Pred pred) {
  long n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += pred(img.Pixel(x, y));
  }
  return n;
}

bool Saturated(const uint8_t* p) { return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 60; }
bool Ink(const uint8_t* p) { return std::max({p[0], p[1], p[2]}) < 90; }
bool StripBlue(const uint8_t* p) { return p[2] > 130 && p[0] < 80 && p[2] > p[1] + 40; }
bool GhostPurple(const uint8_t* p) { return p[0] > p[1] + 40 && p[2] > p[1] + 40 && p[0] < 200; }

TEST(FrameSequence, ChaseCameraKeepsADriftingAirframeInTheMiddleOfTheFrame) {
  const RunFolder run(kFree);
  const RunLog& log = run.log();
  const FrameSequence frames(log, nullptr, 2.0);  // t = 0, 0.5, .., 6 s
  ASSERT_EQ(frames.size(), 13u);
  const Eigen::Vector3d p_end = log.poses[frames.row(12)].p_W;
  ASSERT_GT(p_end.head<2>().norm(), 2.0) << "the run must drift for this test to mean anything";
  // The fixed camera loses it: its projected centre leaves the picture.
  double x = 0, y = 0;
  const double aspect = static_cast<double>(kW) / kH;
  const bool in_front = ProjectToPixel(CameraFor(CameraView::kFixed, p_end, aspect), p_end, kW, kH, &x, &y);
  EXPECT_FALSE(in_front && x >= 0 && x < kW && y >= 0 && y < kH) << x << ", " << y;

  Renderer r(kW, kH);
  for (size_t k = 0; k < frames.size(); ++k) {
    SCOPED_TRACE(k);
    const Eigen::Vector3d& p = log.poses[frames.row(k)].p_W;
    ASSERT_TRUE(ProjectToPixel(CameraFor(CameraView::kChase, p, aspect), p, kW, kH, &x, &y));
    EXPECT_NEAR(x, kW / 2.0, 0.25 * kW);
    EXPECT_NEAR(y, kH / 2.0, 0.25 * kH);
    // And in the pixels: the airframe's colours are centred, and all but a few inside the middle 3/4.
    const Image img = frames.Draw(&r, k, {CameraView::kChase, false});
    double cx = 0, cy = 0;
    long all = 0;
    for (int py = 0; py < kH; ++py) {
      for (int px = 0; px < kW; ++px) {
        if (!Saturated(img.Pixel(px, py))) continue;
        cx += px, cy += py, ++all;
      }
    }
    ASSERT_GT(all, kW * kH / 100);
    EXPECT_NEAR(cx / static_cast<double>(all), kW / 2.0, 0.15 * kW);
    EXPECT_NEAR(cy / static_cast<double>(all), kH / 2.0, 0.15 * kH);
    const long middle = Count(img, kW / 8, kH / 8, 7 * kW / 8, 7 * kH / 8, Saturated);
    EXPECT_GT(middle, 0.95 * static_cast<double>(all));
  }
}

TEST(FrameSequence, ChaseCameraKeepsASlungLoadAndItsAirframeInView) {
  const RunFolder run({{"duration_s", "4"}}, "payload/slung.yaml");
  const RunLog& log = run.log();
  ASSERT_TRUE(log.scene.has_slung);
  const FrameSequence frames(log, nullptr, 4.0);  // a quarter of the 1.4 s swing apart
  const auto brown = [](const uint8_t* p) {
    return p[0] > p[1] + 10 && p[1] > p[2] + 8 && p[0] - p[2] > 25 && p[0] < 150;
  };
  Renderer r(kW, kH);
  const double aspect = static_cast<double>(kW) / kH;
  for (size_t k = 0; k < frames.size(); ++k) {
    SCOPED_TRACE(k);
    const RenderPose& pose = log.poses[frames.row(k)];
    const CameraAim aim = AimOf(log.scene, pose, FrameExtras{});
    const CameraMatrices cam = CameraFor(CameraView::kChase, aim.target_W, aspect, aim.zoom);
    // The sphere 0.55 m below the airframe and the airframe both inside the middle 80% of the picture.
    for (const Eigen::Vector3d& q : {Eigen::Vector3d(pose.p_W + pose.p_BS_W), pose.p_W}) {
      double x = 0, y = 0;
      ASSERT_TRUE(ProjectToPixel(cam, q, kW, kH, &x, &y));
      EXPECT_GT(x, 0.1 * kW);
      EXPECT_LT(x, 0.9 * kW);
      EXPECT_GT(y, 0.1 * kH);
      EXPECT_LT(y, 0.9 * kH);
    }
    const Image img = frames.Draw(&r, k, {CameraView::kChase, false});
    EXPECT_GT(Count(img, 0, 0, kW, kH, brown), 3);  // the 2 cm sphere, about 2 px in radius here
  }
}

TEST(FrameSequence, HudTextAndStripArePresentOnlyWithTheHud) {
  const RunFolder run(kFree);
  const FrameSequence frames(run.log(), nullptr, 2.0);
  Renderer r(kW, kH, true);
  const size_t k = 6;  // t = 3 s: the strip has three seconds of error to show
  const Image with = frames.Draw(&r, k, {CameraView::kChase, true});
  const Image without = frames.Draw(&r, k, {CameraView::kChase, false});
  // Text at the top-left (time and angles): dark glyph pixels over a light backing.
  EXPECT_GT(Count(with, 0, 0, kW / 2, kH / 5, Ink), 40);
  EXPECT_EQ(Count(without, 0, 0, kW / 2, kH / 5, Ink), 0);
  // The strip under the 3-D view: the roll error's blue line.
  FrameExtras hud;
  hud.hud = true;
  hud.strip.resize(1);
  const int strip_top = r.ViewHeight(hud);
  EXPECT_LT(strip_top, kH);
  EXPECT_GT(Count(with, 0, strip_top, kW, kH, StripBlue), 20);
  EXPECT_EQ(Count(without, 0, strip_top, kW, kH, StripBlue), 0);
}

TEST(FrameSequence, AGhostRunIsDrawnOverTheFirst) {
  const RunFolder run(kFree);
  std::vector<Override> still = kFree;
  still.push_back({"disturbance.amplitude_N", "0"});  // no force: it hovers at the origin
  const RunFolder ghost(still);
  EXPECT_NO_THROW(CheckGhost(run.log(), ghost.log()));
  const FrameSequence alone(run.log(), nullptr, 2.0);
  const FrameSequence both(run.log(), &ghost.log(), 2.0);
  Renderer r(kW, kH);
  const Image a = alone.Draw(&r, 4, {CameraView::kChase, false});
  const Image b = both.Draw(&r, 4, {CameraView::kChase, false});
  long differing = 0;
  for (size_t i = 0; i < a.rgb.size(); i += 3) differing += a.rgb[i] != b.rgb[i] || a.rgb[i + 2] != b.rgb[i + 2];
  EXPECT_GT(differing, kW * kH / 50);
  const long purple_alone = Count(a, 0, 0, kW, kH, GhostPurple), purple_both = Count(b, 0, 0, kW, kH, GhostPurple);
  EXPECT_GT(purple_both, 10 * purple_alone + 20) << purple_alone;
}

TEST(FrameSequence, ArrowScalesAreRoundAndKeepTheArrowInFrame) {
  EXPECT_EQ(RoundScaleDown(0.6), 0.5);
  EXPECT_EQ(RoundScaleDown(1.5), 1.0);
  EXPECT_EQ(RoundScaleDown(0.3), 0.2);
  EXPECT_EQ(RoundScaleDown(2.0), 2.0);
  EXPECT_DOUBLE_EQ(RoundScaleDown(0.0667), 0.05);
  // A constant 0.5 N (which a 1 m/N arrow would draw 0.5 m long): 0.5 m/N, the arrow 0.25 m.
  const RunFolder run({{"disturbance.waveform", "constant"}, {"disturbance.amplitude_N", "0.5"}, {"duration_s", "1"}});
  const RunLog& log = run.log();
  EXPECT_EQ(log.scene.arrow_m_per_N, 0.5);
  for (const RenderPose& p : log.poses) {
    const Eigen::Vector3d tail = p.p_W + Eigen::Vector3d(0, 0, 0.02 + p.dist_N * log.scene.arrow_m_per_N);
    double x = 0, y = 0;
    ASSERT_TRUE(ProjectToPixel(CameraFor(CameraView::kChase, p.p_W, 4.0 / 3.0), tail, kW, kH, &x, &y));
    ASSERT_GT(y, 0.05 * kH) << "arrow tail near the top edge at t = " << &p - log.poses.data();
  }
}

// A log of one row with wind and a payload, as a run with those disturbances writes it.
class OptionalColumnsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("frame_sequence_cols_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void Write(const std::string& summary, const std::string& csv) {
    std::ofstream(dir_ / "summary.json") << summary;
    std::ofstream(dir_ / "timeseries.csv") << csv;
  }
  fs::path dir_;
};

constexpr const char* kHeader = "t_s,roll_rad,pitch_rad,yaw_rad,x_m,y_m,z_m,w1_radps,w2_radps,w3_radps,w4_radps";

TEST_F(OptionalColumnsTest, WindAndPayloadAreReadAndDrawn) {
  Write(R"({"scenario": {"model": {"arm_m": 0.27}, "controller": {"type": "pd"}, "physics": {"plant": "rigid"},
            "disturbances": [{"type": "wind"}, {"type": "payload", "offset_m": [0.0, 0.0, -0.1]}]}})",
        std::string(kHeader) + ",wind_x_mps,wind_y_mps,wind_z_mps,payload_mass_kg\n" +
            "0,0,0,0,0,0,0,900,900,900,900,4,-2,0,0.2\n0.5,0,0,0,0,0,0,900,900,900,900,0,0,0,0\n");
  const RunLog log = LoadRun(dir_.string());
  EXPECT_EQ(log.controller, "pd");
  EXPECT_EQ(log.plant, "rigid");
  EXPECT_FALSE(log.scene.has_point_force);
  ASSERT_TRUE(log.scene.has_wind);
  ASSERT_TRUE(log.scene.has_payload);
  EXPECT_EQ(log.poses[0].wind_W_mps, Eigen::Vector3d(4, -2, 0));
  EXPECT_EQ(log.poses[0].payload_kg, 0.2);
  EXPECT_EQ(log.scene.payload_offset_m, (std::array<double, 3>{0.0, 0.0, -0.1}));
  // |wind| = sqrt(20) = 4.47 m/s: 0.4 m / 4.47 = 0.089 m per m/s, rounded down to 0.05.
  EXPECT_EQ(log.scene.wind_m_per_mps, 0.05);

  Renderer r(kW, kH);
  const auto green = [](const uint8_t* p) { return p[1] > p[0] + 60 && p[1] > p[2] + 20 && p[0] < 60; };
  RenderScene calm = log.scene;
  calm.has_wind = false;
  const Image windy = r.Render(log.scene, log.poses[0], CameraView::kChase);
  const Image still = r.Render(calm, log.poses[0], CameraView::kChase);
  EXPECT_GT(Count(windy, 0, 0, kW, kH, green), Count(still, 0, 0, kW, kH, green) + 20);  // the wind arrow
  // The payload's box, while carried, and not after the drop.
  RenderPose dropped = log.poses[0];
  dropped.payload_kg = 0.0;
  EXPECT_NE(r.Render(log.scene, log.poses[0], CameraView::kSide).rgb,
            r.Render(log.scene, dropped, CameraView::kSide).rgb);
}

TEST_F(OptionalColumnsTest, ErrorIsTheOuterLoopsCommandOrTheScenariosReferenceMinusTheState) {
  // A roll step to 0.1 rad at t = 0.5 s in the summary's reference.
  Write(R"({"scenario": {"model": {"arm_m": 0.27}, "controller": {"type": "pd"},
            "reference": {"roll_rad": 0.0, "steps": [{"t_s": 0.5, "axis": "roll", "value_rad": 0.1}]}}})",
        std::string(kHeader) + "\n0,0.02,0.01,0,0,0,0,900,900,900,900\n1,0.03,0,0,0,0,0,900,900,900,900\n");
  RunLog log = LoadRun(dir_.string());
  EXPECT_DOUBLE_EQ(log.roll_error_rad[0], -0.02);
  EXPECT_DOUBLE_EQ(log.pitch_error_rad[0], -0.01);
  EXPECT_DOUBLE_EQ(log.roll_error_rad[1], 0.1 - 0.03);
  // An outer loop's commanded attitude wins over the scenario's.
  Write(R"({"scenario": {"model": {"arm_m": 0.27}, "controller": {"type": "position", "inner": {"type": "indi"}}}})",
        std::string(kHeader) + ",roll_des_rad,pitch_des_rad\n0,0.02,0.01,0,0,0,0,900,900,900,900,0.05,-0.04\n");
  log = LoadRun(dir_.string());
  EXPECT_EQ(log.controller, "position around indi");
  EXPECT_DOUBLE_EQ(log.roll_error_rad[0], 0.05 - 0.02);
  EXPECT_DOUBLE_EQ(log.pitch_error_rad[0], -0.04 - 0.01);
}

TEST(FontAtlas, DrawsGlyphsWhereAndAsWideAsItSays) {
  const FontAtlas font(FindHudFont(), 14);
  EXPECT_GT(font.Width("WWW"), font.Width("iii"));
  EXPECT_GT(font.line_height(), font.ascent());
  Image img;
  img.width = 100;
  img.height = 30;
  img.rgb.assign(100 * 30 * 3, 255);
  const int end = font.Draw(&img, 10, 20, "roll 0.1\u00b0", {0, 0, 0});
  EXPECT_EQ(end, 10 + font.Width("roll 0.1\u00b0"));
  // Ink only inside the text's box (a pixel of slack each side for anti-aliasing).
  EXPECT_GT(Count(img, 9, 20 - font.ascent() - 1, end + 1, 24, [](const uint8_t* p) { return p[0] < 128; }), 20);
  EXPECT_EQ(Count(img, end + 2, 0, 100, 30, [](const uint8_t* p) { return p[0] < 250; }), 0);
  EXPECT_EQ(Count(img, 0, 0, 8, 30, [](const uint8_t* p) { return p[0] < 250; }), 0);
  EXPECT_THROW(FontAtlas("/nonexistent/font.ttf", 14), EnvironmentError);
}

}  // namespace
}  // namespace xquad
