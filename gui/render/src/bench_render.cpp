// Frames per second of the scene at 1280x720 in OSMesa (llvmpipe): the C172 on the runway,
// cockpit and chase views, the camera moving a little every frame so nothing is cached.
#include <benchmark/benchmark.h>

#include "render/offscreen_renderer.h"
#include "render/scenario_state.h"
#include "scene/scene.h"

namespace {

using namespace flightsim;

struct World {
  scene::Scene scene;
  render::OffscreenRenderer renderer{1280, 720};
  fdm::rt::Snapshot snapshot =
      render::run_scenario_to(FLIGHTSIM_DATA_DIR "/scene/c172_runway.xml", 0.0, scene.shared_terrain());
};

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
  for (auto _ : state) {
    r.view_parameters.cockpit_yaw_deg = (k % 10) * 0.5;
    r.view_parameters.chase_distance_m = 16.0 + (k % 10) * 0.1;
    ++k;
    w.renderer.draw(w.scene, w.snapshot, r);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Cockpit1280x720(benchmark::State& s) { frames(s, scene::View::Cockpit); }
void BM_Chase1280x720(benchmark::State& s) { frames(s, scene::View::Chase); }
BENCHMARK(BM_Cockpit1280x720)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_Chase1280x720)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
