// Off-screen rendering (renders/): OSMesa context without a display, camera presets, overlays,
// PNG files and MP4 videos, on an inline table-top scene: a grey floor, a red box, a light.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include "mujoco_test.hpp"
#include "renders/camera.hpp"
#include "renders/image.hpp"
#include "renders/overlays.hpp"
#include "renders/render_error.hpp"
#include "renders/renderer.hpp"
#include "renders/video_writer.hpp"
#include "sim/mujoco_model.hpp"

// Mesa's libOSMesa leaks a few hundred bytes per context (its framebuffer bookkeeping, freed by
// no API). LeakSanitizer reads this at exit; it suppresses only allocations made inside
// libOSMesa and mirrors tests/lsan.supp (for LSAN_OPTIONS=suppressions=... with other binaries).
extern "C" __attribute__((used, visibility("default"))) const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

namespace tov {
namespace {

constexpr int kW = 320;
constexpr int kH = 240;

/// The box's centre (world, m): a 10 cm red cube standing on the floor at the object area.
const Vec3 kBox(0.5, 0.0, 0.05);

const char* kSceneXml = R"(
<mujoco model="render_test">
  <visual>
    <global offwidth="640" offheight="480"/>
  </visual>
  <worldbody>
    <light name="sun" pos="0.5 0 2" dir="0 0 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.55 0.55 0.55 1"/>
    <body name="box" pos="0.5 0 0.05">
      <geom name="box" type="box" size="0.05 0.05 0.05" rgba="0.9 0.05 0.05 1"/>
    </body>
    <camera name="overhead" pos="0.5 0 1.2" xyaxes="0 -1 0 1 0 0"/>
  </worldbody>
</mujoco>
)";

bool isRed(const std::uint8_t* p) { return p[0] > 100 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; }
bool isGreen(const std::uint8_t* p) { return p[1] > 100 && p[1] > 2 * p[0] && p[1] > 2 * p[2]; }
bool isBlue(const std::uint8_t* p) { return p[2] > 100 && p[2] > 2 * p[0] && p[2] > 2 * p[1]; }

template <class Pred>
double fraction(const RgbImage& img, Pred pred) {
  long n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) n += pred(img.at(x, y)) ? 1 : 0;
  }
  return static_cast<double>(n) / (static_cast<double>(img.width) * img.height);
}

/// True if `pred` holds for most pixels of the 5x5 block around `px`.
template <class Pred>
bool mostlyAround(const RgbImage& img, const std::array<double, 2>& px, Pred pred) {
  const int cx = static_cast<int>(px[0]);
  const int cy = static_cast<int>(px[1]);
  int n = 0;
  int hits = 0;
  for (int y = cy - 2; y <= cy + 2; ++y) {
    for (int x = cx - 2; x <= cx + 2; ++x) {
      if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
      ++n;
      hits += pred(img.at(x, y)) ? 1 : 0;
    }
  }
  return n > 0 && hits * 2 > n;
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("tov_render_" + std::to_string(::getpid()) + "_" + name)).string();
}

/// Files in the folder of `path` whose names start with its file name (temporaries included).
int siblingsOf(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string stem = fs::path(path).filename().string();
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(path).parent_path())) {
    if (e.path().filename().string().rfind(stem, 0) == 0) ++n;
  }
  return n;
}

class RenderTest : public test::MujocoTest {
 protected:
  void SetUp() override {
    test::MujocoTest::SetUp();
    model_ = loadModelFromString(kSceneXml);
    data_ = makeData(model_.get());
    mj_forward(model_.get(), data_.get());
  }
  /// Looks at the box from the front, close.
  static CameraPreset boxFront() { return CameraPreset::front(kBox, 0.8); }

  MjModelPtr model_;
  MjDataPtr data_;
};

TEST_F(RenderTest, RendersWithoutADisplayAndTheRedBoxLandsWhereItProjects) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  Renderer r(model_.get(), kW, kH);
  EXPECT_NE(r.context().glRenderer().find("llvmpipe"), std::string::npos) << r.context().glRenderer();
  const RgbImage& img = r.render(data_.get(), boxFront());
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);

  const std::uint8_t* corner = img.at(0, 0);
  const double differs =
      fraction(img, [&](const std::uint8_t* p) { return p[0] != corner[0] || p[1] != corner[1] || p[2] != corner[2]; });
  EXPECT_GT(differs, 0.2) << "blank image";
  EXPECT_GT(fraction(img, isRed), 0.015);  // the box covers ~2.4% of the frame

  const auto px = r.project(kBox);
  ASSERT_TRUE(px.has_value());
  // The box is the centre of the view: near the middle of the frame, and red there.
  EXPECT_NEAR((*px)[0], kW / 2.0, 1.0);
  EXPECT_NEAR((*px)[1], kH / 2.0, 1.0);
  EXPECT_TRUE(mostlyAround(img, *px, isRed));
  // A floor point beside the box projects onto grey floor, not red.
  const auto floor_px = r.project(Vec3(0.5, 0.25, 0.0));
  ASSERT_TRUE(floor_px.has_value());
  EXPECT_FALSE(mostlyAround(img, *floor_px, isRed));
}

TEST_F(RenderTest, ImageIsNotUpsideDown) {
  Renderer r(model_.get(), kW, kH);
  // Look at a point above the box: the box is then in the lower half of the picture.
  const RgbImage& img = r.render(data_.get(), CameraPreset::front(Vec3(0.5, 0.0, 0.25), 0.8));
  const auto px = r.project(kBox);
  ASSERT_TRUE(px.has_value());
  EXPECT_GT((*px)[1], kH * 0.6);
  EXPECT_TRUE(mostlyAround(img, *px, isRed));
}

TEST_F(RenderTest, EveryPresetAndTheNamedCameraSeeTheBox) {
  Renderer r(model_.get(), kW, kH);
  const CameraPreset presets[] = {boxFront(), CameraPreset::side(kBox, 0.8), CameraPreset::top(kBox, 0.8),
                                  CameraPreset::named("overhead")};
  for (const CameraPreset& preset : presets) {
    const RgbImage& img = r.render(data_.get(), preset);
    const auto px = r.project(kBox);
    ASSERT_TRUE(px.has_value());
    EXPECT_TRUE(mostlyAround(img, *px, isRed))
        << "azimuth " << preset.azimuth_deg << " camera '" << preset.camera_name << "'";
    EXPECT_GT(fraction(img, isRed), 0.005);
  }
  EXPECT_EQ(r.camera().type, mjCAMERA_FIXED);
}

TEST_F(RenderTest, TopViewHasPlusXUpAndPlusYLeft) {
  Renderer r(model_.get(), kW, kH);
  r.render(data_.get(), CameraPreset::top(kBox, 0.8));
  const auto ahead = r.project(kBox + Vec3(0.1, 0.0, 0.0));
  const auto left = r.project(kBox + Vec3(0.0, 0.1, 0.0));
  ASSERT_TRUE(ahead && left);
  EXPECT_LT((*ahead)[1], kH / 2.0 - 10);
  EXPECT_LT((*left)[0], kW / 2.0 - 10);
}

TEST_F(RenderTest, OverlaysChangeThePixelsWhereTheyProject) {
  Renderer r(model_.get(), kW, kH);
  const RgbImage before = r.render(data_.get(), boxFront());
  EXPECT_LT(fraction(before, isGreen), 0.001);
  EXPECT_LT(fraction(before, isBlue), 0.001);

  // A green dotted line on the floor in front of the box, a blue arrow standing beside it.
  const std::vector<Vec3> line = {Vec3(0.62, -0.2, 0.01), Vec3(0.62, 0.2, 0.01)};
  const Vec3 arrow_from(0.5, 0.15, 0.0);
  const Vec3 force(0.0, 0.0, 2.0);  // N
  int added = 0;
  const RgbImage& after = r.render(data_.get(), boxFront(), [&](mjvScene* scn) {
    added += addDottedPolyline(scn, line, 0.04, 0.01, kOverlayGreen);
    added += addArrow(scn, arrow_from, force, 0.1, 0.012, kOverlayBlue);  // 0.1 m/N: 20 cm
  });
  EXPECT_EQ(added, 11 + 1);
  EXPECT_GT(fraction(after, isGreen), 0.002);
  EXPECT_GT(fraction(after, isBlue), 0.002);

  const auto dot = r.project(Vec3(0.62, 0.0, 0.01));  // the middle dot
  const auto shaft = r.project(arrow_from + Vec3(0.0, 0.0, 0.08));
  ASSERT_TRUE(dot && shaft);
  EXPECT_TRUE(mostlyAround(after, *dot, isGreen));
  EXPECT_FALSE(mostlyAround(before, *dot, isGreen));
  EXPECT_TRUE(mostlyAround(after, *shaft, isBlue));
  EXPECT_FALSE(mostlyAround(before, *shaft, isBlue));

  // The overlay is per render: the next frame without one is the first one again.
  const RgbImage& again = r.render(data_.get(), boxFront());
  EXPECT_EQ(again.pixels, before.pixels);
}

TEST_F(RenderTest, TwoRenderersOnOneThreadKeepTheirOwnContexts) {
  Renderer a(model_.get(), kW, kH);
  const RgbImage first = a.render(data_.get(), boxFront());
  Renderer b(model_.get(), 160, 120);
  b.render(data_.get(), CameraPreset::top(kBox, 0.8));
  EXPECT_EQ(a.render(data_.get(), boxFront()).pixels, first.pixels);
}

TEST_F(RenderTest, TwoThreadsRenderingAtOnceGetTheFramesOfOne) {
  // As a user's own pool may do (reproduce's renders one job at a time): a renderer per worker,
  // made, used and destroyed while the other worker renders. Each worker's frames must be those
  // of a renderer alone.
  const RgbImage alone = Renderer(model_.get(), kW, kH).render(data_.get(), boxFront());
  std::vector<int> mismatches(2, 0);
  std::vector<std::thread> workers;
  for (int w = 0; w < 2; ++w)
    workers.emplace_back([&, w] {
      MjDataPtr d = makeData(model_.get());  // one mjData per thread
      mj_forward(model_.get(), d.get());
      for (int round = 0; round < 4; ++round) {
        Renderer r(model_.get(), kW, kH);
        for (int frame = 0; frame < 5; ++frame) mismatches[w] += r.render(d.get(), boxFront()).pixels != alone.pixels;
      }
    });
  for (std::thread& t : workers) t.join();
  EXPECT_EQ(mismatches[0], 0);
  EXPECT_EQ(mismatches[1], 0);
}

TEST_F(RenderTest, LlvmpipeRasterizesOnTheRenderingThreadWithNoThreadsOfItsOwn) {
  // renders/offscreen_context.cpp sets LP_NUM_THREADS=0 before any context exists, so that
  // llvmpipe's fence race with its rasterizer threads (tests/osmesa_fence_race.cpp) cannot
  // happen. Mesa names those threads "llvmpipe-N"; none may exist once a frame is rendered.
  const char* requested = std::getenv("LP_NUM_THREADS");
  ASSERT_NE(requested, nullptr);
  ASSERT_STREQ(requested, "0") << "the test's environment asked llvmpipe for threads";
  Renderer r(model_.get(), kW, kH);
  r.render(data_.get(), boxFront());
  int threads = 0;
  std::vector<std::string> rasterizers;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    ++threads;
    std::string name;
    std::getline(std::ifstream(task.path() / "comm"), name);
    if (name.rfind("llvmpipe", 0) == 0) rasterizers.push_back(name);
  }
  EXPECT_GE(threads, 1);
  EXPECT_TRUE(rasterizers.empty()) << rasterizers.size() << " rasterizer threads, first " << rasterizers.front();
}

TEST_F(RenderTest, FrameLargerThanTheModelsOffscreenBufferIsAClearError) {
  try {
    Renderer r(model_.get(), 800, 480);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("800x480"), std::string::npos) << what;
    EXPECT_NE(what.find("640x480"), std::string::npos) << what;
    EXPECT_NE(what.find("offwidth"), std::string::npos) << what;
  }
  EXPECT_THROW(Renderer(model_.get(), 0, 240), RenderError);
}

TEST_F(RenderTest, UnknownNamedCameraIsAClearError) {
  Renderer r(model_.get(), kW, kH);
  try {
    r.render(data_.get(), CameraPreset::named("no_such_camera"));
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_camera"), std::string::npos);
  }
}

TEST_F(RenderTest, PngRoundTripsThroughLibpng) {
  Renderer r(model_.get(), kW, kH);
  r.render(data_.get(), boxFront());
  const std::string path = tempPath("frame.png");
  r.writePng(path);
  const RgbImage back = readPng(path);
  EXPECT_EQ(back.width, kW);
  EXPECT_EQ(back.height, kH);
  EXPECT_EQ(back.pixels, r.image().pixels);
  EXPECT_EQ(siblingsOf(path), 1) << "a temporary was left behind";
  std::filesystem::remove(path);
  EXPECT_THROW(readPng(path), RenderError);
}

TEST_F(RenderTest, TenFrameMp4IsWrittenAndDecodes) {
  Renderer r(model_.get(), kW, kH);
  const std::string path = tempPath("clip.mp4");
  {
    VideoWriter video(path, kW, kH, 10.0);
    for (int i = 0; i < 10; ++i) {
      CameraPreset cam = boxFront();
      cam.azimuth_deg += 9.0 * i;
      video.write(r.render(data_.get(), cam));
    }
    EXPECT_FALSE(std::filesystem::exists(path)) << "visible before close()";
    video.close();
    EXPECT_EQ(video.frameCount(), 10);
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_GT(std::filesystem::file_size(path), 0u);
  EXPECT_EQ(siblingsOf(path), 1) << "a temporary was left behind";
  const std::string check = "ffmpeg -v error -i '" + path + "' -f null - </dev/null";
  EXPECT_EQ(std::system(check.c_str()), 0) << check;
  std::filesystem::remove(path);
}

TEST_F(RenderTest, VideoWriterErrorsAreClearAndLeaveNoFile) {
  const std::string path = tempPath("bad.mp4");
  RgbImage frame;
  frame.resize(kW, kH);

  try {
    VideoWriter video(path, kW, kH, 10.0, "/nonexistent/ffmpeg");
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
  EXPECT_THROW(VideoWriter(path, 321, 240, 10.0), RenderError);  // odd width: no yuv420p
  EXPECT_THROW(VideoWriter(path, kW, kH, 0.0), RenderError);

  // A "ffmpeg" that exits at once with status 1: the failure surfaces, no file appears.
  EXPECT_THROW(
      {
        VideoWriter video(path, kW, kH, 10.0, "false");
        for (int i = 0; i < 10; ++i) video.write(frame);
        video.close();
      },
      RenderError);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(siblingsOf(path), 0);

  // Destroyed without close(): ffmpeg is stopped and nothing is published.
  {
    VideoWriter video(path, kW, kH, 10.0);
    video.write(frame);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(siblingsOf(path), 0);
}

// ---- overlays on a bare mjvScene (no GL needed) ----

class OverlayTest : public RenderTest {
 protected:
  void makeScene(int maxgeom) {
    mjv_defaultScene(&scn_);
    mjv_makeScene(model_.get(), &scn_, maxgeom);
  }
  void TearDown() override {
    mjv_freeScene(&scn_);
    RenderTest::TearDown();
  }
  mjvScene scn_{};
};

TEST_F(OverlayTest, DotsAreEvenlySpacedAlongThePolylineAcrossCorners) {
  makeScene(100);
  const std::vector<Vec3> pts = {Vec3(0, 0, 0), Vec3(0.5, 0, 0), Vec3(0.5, 0.5, 0)};
  ASSERT_EQ(addDottedPolyline(&scn_, pts, 0.25, 0.01), 5);
  const double expected[5][2] = {{0, 0}, {0.25, 0}, {0.5, 0}, {0.5, 0.25}, {0.5, 0.5}};
  for (int i = 0; i < 5; ++i) {
    const mjvGeom& g = scn_.geoms[i];
    EXPECT_EQ(g.type, mjGEOM_SPHERE);
    EXPECT_EQ(g.category, mjCAT_DECOR);
    EXPECT_NEAR(g.pos[0], expected[i][0], 1e-6);
    EXPECT_NEAR(g.pos[1], expected[i][1], 1e-6);
    EXPECT_FLOAT_EQ(g.size[0], 0.01f);
    EXPECT_FLOAT_EQ(g.rgba[0], kOverlayRed[0]);
  }
}

TEST_F(OverlayTest, AFullSceneDropsGeomsInsteadOfOverflowing) {
  makeScene(4);
  const std::vector<Vec3> pts = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  EXPECT_EQ(addDottedPolyline(&scn_, pts, 0.1), 4);
  EXPECT_EQ(scn_.ngeom, 4);
  EXPECT_EQ(addArrow(&scn_, Vec3::Zero(), Vec3::UnitX()), 0);
  EXPECT_EQ(addFrame(&scn_, Pose::Identity()), 0);
  EXPECT_EQ(scn_.ngeom, 4);
}

TEST_F(OverlayTest, PolylineEllipsoidArrowAndFrameGeoms) {
  makeScene(100);
  const std::vector<Vec3> path = {Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.1, 0, 0), Vec3(0.1, 0.2, 0)};
  EXPECT_EQ(addPolyline(&scn_, path, 0.002), 2);  // the zero-length segment is skipped
  EXPECT_EQ(scn_.geoms[0].type, mjGEOM_CAPSULE);
  EXPECT_NEAR(scn_.geoms[1].pos[1], 0.1, 1e-6);  // capsule centred on its segment

  const Mat3 R = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix();
  EXPECT_EQ(addEllipsoid(&scn_, Vec3(1, 2, 3), R, Vec3(0.3, 0.2, 0.0)), 1);
  const mjvGeom& e = scn_.geoms[2];
  EXPECT_EQ(e.type, mjGEOM_ELLIPSOID);
  EXPECT_FLOAT_EQ(e.size[0], 0.3f);
  EXPECT_FLOAT_EQ(e.size[2], 1e-5f);  // a flat ellipsoid still draws
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(e.mat[3 * r + c], R(r, c), 1e-6);
  }

  EXPECT_EQ(addArrow(&scn_, Vec3(0, 0, 0), Vec3(0, 0, 4), 0.05), 1);  // 4 N at 5 cm/N
  const mjvGeom& a = scn_.geoms[3];
  EXPECT_EQ(a.type, mjGEOM_ARROW);
  EXPECT_NEAR(a.size[2], 0.2, 1e-6);
  EXPECT_EQ(addArrow(&scn_, Vec3(0, 0, 0), Vec3::Zero()), 0);
  EXPECT_EQ(addArrow(&scn_, Vec3(0, 0, NAN), Vec3::UnitX()), 0);

  EXPECT_EQ(addFrame(&scn_, Pose::Identity(), 0.1), 3);
  EXPECT_EQ(scn_.ngeom, 7);

  EXPECT_EQ(addLineStrip(&scn_, path, 3.0), 2);
  EXPECT_EQ(scn_.geoms[7].type, mjGEOM_LINE);
  EXPECT_FLOAT_EQ(scn_.geoms[7].size[0], 3.0f);  // pixels
  EXPECT_EQ(scn_.ngeom, 9);
}

}  // namespace
}  // namespace tov
