// Frames per second of the scene at 1280x720 in OSMesa (llvmpipe): the C172 on the runway,
// cockpit and chase views, the camera moving a little every frame so nothing is cached.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>

#include <sys/resource.h>

#include "render/offscreen_renderer.h"
#include "render/scenario_state.h"
#include "scene/scene.h"

namespace {

using namespace flightsim;

fdm::rt::Snapshot threshold(const fdm::HeightfieldTerrain& t) {
  const fdm::PavedArea& rw = t.parameters().airfield.runway;
  const Eigen::Vector2d along(std::sin(rw.heading_rad), std::cos(rw.heading_rad));
  return render::placed_snapshot(t, rw.centre_en_m - (0.5 * rw.length_m - 10.0) * along, 1.33, 92.0, 2.1);
}

// FLIGHTSIM_BENCH_SHADERS: another shader folder (to weigh a shader's cost against a trivial one).
scene::SceneOptions options() {
  scene::SceneOptions o;
  if (const char* dir = std::getenv("FLIGHTSIM_BENCH_SHADERS")) o.shader_dir = dir;
  if (std::getenv("FLIGHTSIM_BENCH_NO_TREES")) o.trees = false;
  return o;
}

struct World {
  scene::Scene scene{options()};
  render::OffscreenRenderer renderer{1280, 720};
  // The C172 on the threshold of runway 09, as data/scenarios/c172/runway.xml places it.
  fdm::rt::Snapshot snapshot = threshold(scene.terrain());
};

// CPU time of the whole process (this thread and llvmpipe's), user plus system [s].
double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

World& world() {
  static World w;
  return w;
}

void frames(benchmark::State& state, scene::View view) {
  World& w = world();
  scene::FrameRequest r;
  r.view = view;
  w.renderer.draw(w.scene, w.snapshot, r);  // first frame: shader compile and JIT
  int k = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    r.view_parameters.cockpit_yaw_deg = (k % 10) * 0.5;
    r.view_parameters.chase_distance_m = 16.0 + (k % 10) * 0.1;
    ++k;
    w.renderer.draw(w.scene, w.snapshot, r);
  }
  // CPU time per frame: on a shared machine the wall time depends on the others' load, this less.
  state.counters["cpu_ms"] = 1e3 * (process_cpu_s() - cpu0) / static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Cockpit1280x720(benchmark::State& s) { frames(s, scene::View::Cockpit); }
void BM_Chase1280x720(benchmark::State& s) { frames(s, scene::View::Chase); }
// Wall time: llvmpipe draws on its own threads, the calling thread mostly waits in glFinish.
BENCHMARK(BM_Cockpit1280x720)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_Chase1280x720)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
