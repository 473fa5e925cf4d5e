// Rendering speed on this machine's CPU (OSMesa unless MUJOCO_GL says otherwise): a 640x480
// RGB-D capture from the shelf scene's d435i camera, and a 1280x720 video frame of the table
// scene with overlays, rendered and read back (and, separately, also piped to ffmpeg).

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <filesystem>
#include <memory>

#include "bench/private_temp_dir.h"
#include "control/arm_ik.h"
#include "control/platform_geometry.h"
#include "render/gl_context.h"
#include "render/overlay.h"
#include "render/rgbd_camera.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"
#include "scenario/scenario_loader.h"
#include "sim/data_paths.h"
#include "sim/scene_builder.h"
#include "sim/sim_backend.h"

namespace rg {
namespace {

GlContext& gl() {
  static GlContext context(select_gl_backend());
  return context;
}

// the scenario's scene with the arm at its home pose and the object placed
struct Scene {
  Scenario s;
  ModelPtr model;
  std::unique_ptr<SimBackend> backend;
  explicit Scene(const std::string& scene) {
    s = load_scenario(resolve_data_path("scenarios/table_cup.yaml", "bench"),
                      {"model.scene=" + scene});
    model = build_model(s);
    backend = std::make_unique<SimBackend>(model.get(), s, s.seed);
    backend->place_object("object", s.task.target_xy[0], s.task.target_xy[1], 0.0,
                          s.scene.surface_z);
    const ArmIkResult home = solve_arm_ik_horizontal(PlatformGeometry().arm,
                                                     Eigen::Vector3d(s.arm.home_palm.data()), 0.0);
    std::array<double, kArmJoints> q{};
    for (int i = 0; i < kArmJoints; ++i) q[i] = home.q[i];
    backend->reset(q, {});
  }
};

void BM_RgbdCapture640x480(benchmark::State& state) {
  gl().make_current();
  Scene scene("models/scenes/shelf.xml");
  CameraConfig config;
  config.segmentation = state.range(0) != 0;
  config.noise = DepthNoise::d435i();
  RgbdCamera camera(scene.model.get(), "d435i", config);
  RgbdFrame frame;
  for (auto _ : state) {
    camera.capture(scene.backend->data(), frame);
    benchmark::DoNotOptimize(frame.depth.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RgbdCapture640x480)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("segmentation")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_VideoFrame1280x720(benchmark::State& state) {
  gl().make_current();
  Scene scene("models/scenes/table.xml");
  const mjModel* m = scene.model.get();
  SceneRenderer renderer(m, 1280, 720);
  renderer.set_view(ViewSpec{});
  Overlay overlay(m, scene.s.sensors.tof_max_range);
  OverlayState overlay_state;
  std::vector<unsigned char> rgb(1280 * 720 * 3);
  std::unique_ptr<VideoWriter> writer;
  const bench::PrivateTempDir tmp("rg_render_bench_");
  if (state.range(0)) {
    writer = std::make_unique<VideoWriter>((tmp.path() / "frames.mp4").string(), 1280, 720, 30);
  }
  for (auto _ : state) {
    renderer.update(scene.backend->data());
    overlay.fill_defaults(m, renderer.snapshot(), overlay_state);
    overlay.add_geoms(m, renderer.snapshot(), overlay_state, &renderer.scene());
    renderer.render();
    renderer.text(Overlay::text(renderer.snapshot(), overlay_state));
    renderer.read(rgb.data(), nullptr);
    if (writer) writer->write(rgb.data());
  }
  if (writer) writer->close();
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VideoFrame1280x720)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("encode")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace rg

BENCHMARK_MAIN();
