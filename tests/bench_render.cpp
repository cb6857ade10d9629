// Off-screen rendering speed (Google Benchmark): milliseconds per 640x480 frame of the Viper s850
// model (mjv_updateScene + mjr_render + mjr_readPixels + the vertical flip), OSMesa / llvmpipe.
// Every benchmark runs 5 repetitions and reports mean, median, stddev and cv; the target is a
// median under 40 ms. llvmpipe's rasterizer thread count is LP_NUM_THREADS: 0 (none)
// unless the environment sets it (renders/offscreen_context.cpp says why).
//
//   ./build/release/tests/tov_render_bench
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "renders/overlays.hpp"
#include "renders/renderer.hpp"
#include "sim/mujoco_model.hpp"

namespace tov {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

/// The Viper at its "home" keyframe (gripper down over the object area), or at qpos0.
struct ViperScene {
  MjModelPtr model = loadModel(std::string(TOV_SOURCE_DIR) + "/models/viper_s850.xml");
  MjDataPtr data = makeData(model.get());
  ViperScene() {
    const int key = mj_name2id(model.get(), mjOBJ_KEY, "home");
    if (key >= 0) mj_resetDataKeyframe(model.get(), data.get(), key);
    mj_forward(model.get(), data.get());
  }
};

ViperScene& viper() {
  static ViperScene scene;
  return scene;
}

/// The whole robot and the object area, from the front.
CameraPreset viperView() { return CameraPreset::front(Vec3(0.3, 0.0, 0.35), 2.0); }

void BM_RenderViper640x480(benchmark::State& state) {
  ViperScene& s = viper();
  Renderer r(s.model.get(), kWidth, kHeight);
  const CameraPreset cam = viperView();
  r.render(s.data.get(), cam);  // first frame: shader and display-list warm-up
  for (auto _ : state) {
    const RgbImage& img = r.render(s.data.get(), cam);
    benchmark::DoNotOptimize(img.pixels.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderViper640x480)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();

/// The same with a figure's overlays: a 100-point dotted path, a planned path, an ellipsoid,
/// a force arrow and a frame triad.
void BM_RenderViper640x480WithOverlays(benchmark::State& state) {
  ViperScene& s = viper();
  Renderer r(s.model.get(), kWidth, kHeight);
  const CameraPreset cam = viperView();
  std::vector<Vec3> path;
  for (int i = 0; i < 100; ++i) path.emplace_back(0.6, -0.1 + 0.0035 * i, 0.025 + 0.0015 * i);
  const Mat3 R = Mat3::Identity();
  const Pose tcp = Pose(Eigen::Translation3d(0.6, -0.1, 0.275));
  auto overlay = [&](mjvScene* scn) {
    addDottedPolyline(scn, path, 0.01);
    addPolyline(scn, path);
    addEllipsoid(scn, tcp.translation(), R, Vec3(0.08, 0.05, 0.02));
    addArrow(scn, tcp.translation(), Vec3(0.0, 3.0, 0.0), 0.03);
    addFrame(scn, tcp);
  };
  r.render(s.data.get(), cam, overlay);
  for (auto _ : state) {
    const RgbImage& img = r.render(s.data.get(), cam, overlay);
    benchmark::DoNotOptimize(img.pixels.data());
  }
}
BENCHMARK(BM_RenderViper640x480WithOverlays)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();

/// A frame of a trial video as `tovsim run --render` draws it: the table-top scene (shadows, two
/// lights, the objects) from its `front` camera with the trial overlays (dotted object path,
/// planned gripper path as a line strip, 5 manipulability ellipsoids).
void BM_RenderTabletopTrialFrame640x480(benchmark::State& state) {
  MjModelPtr model = loadModel(std::string(TOV_SOURCE_DIR) + "/models/scene_tabletop.xml");
  MjDataPtr data = makeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), mj_name2id(model.get(), mjOBJ_KEY, "home"));
  mj_forward(model.get(), data.get());
  Renderer r(model.get(), kWidth, kHeight);
  const CameraPreset cam = CameraPreset::named("front");
  std::vector<Vec3> object_path, gripper_path;
  for (int i = 0; i <= 120; ++i) {
    object_path.emplace_back(0.6, -0.1 + 0.35 * i / 120.0, 0.025 + 0.15 * i / 120.0);
    gripper_path.push_back(object_path.back());
  }
  auto overlay = [&](mjvScene* scn) {
    addDottedPolyline(scn, object_path, 0.02);
    addLineStrip(scn, gripper_path);
    for (int e = 0; e < 5; ++e) addEllipsoid(scn, object_path[30 * e], Mat3::Identity(), Vec3(0.03, 0.02, 0.01));
  };
  r.render(data.get(), cam, overlay);
  for (auto _ : state) {
    const RgbImage& img = r.render(data.get(), cam, overlay);
    benchmark::DoNotOptimize(img.pixels.data());
  }
}
BENCHMARK(BM_RenderTabletopTrialFrame640x480)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();

}  // namespace
}  // namespace tov

int main(int argc, char** argv) {
  {
    // The GL implementation and llvmpipe's thread count go into the report's context.
    const tov::OffscreenContext probe(tov::viper().model.get(), tov::kWidth, tov::kHeight);
    benchmark::AddCustomContext("gl_renderer", probe.glRenderer());
    const char* threads = std::getenv("LP_NUM_THREADS");
    benchmark::AddCustomContext("LP_NUM_THREADS", threads != nullptr ? threads : "unset");
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
