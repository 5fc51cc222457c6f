// Instructions per frame, for callgrind (the machine is shared, so wall and CPU times are noisy):
// the C172 on the threshold of runway 09 at 1280x720, the view given, FRAMES frames after a
// warm-up of the same frames (shader compile and JIT). Run with LP_NUM_THREADS=0 so that llvmpipe rasterizes
// on this thread, where callgrind's client requests count it:
//   LP_NUM_THREADS=0 valgrind --tool=callgrind --instr-atstart=no frame_profile cockpit 3
// and divide the dump's Ir by FRAMES. Without valgrind it prints the process CPU per frame.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <sys/resource.h>
#include <valgrind/callgrind.h>

#include "render/offscreen_renderer.h"
#include "render/scenario_state.h"
#include "scene/scene.h"

namespace {

using namespace flightsim;

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

scene::View view_named(const std::string& name) {
  if (name == "cockpit") return scene::View::Cockpit;
  if (name == "tower") return scene::View::Tower;
  if (name == "orbit") return scene::View::Orbit;
  return scene::View::Chase;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string view = argc > 1 ? argv[1] : "chase";
  const int frames = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  scene::SceneOptions o;
  if (const char* dir = std::getenv("FLIGHTSIM_BENCH_SHADERS")) o.shader_dir = dir;
  scene::Scene scene(o);
  render::OffscreenRenderer renderer(1280, 720);
  const fdm::PavedArea& rw = scene.terrain().parameters().airfield.runway;
  const Eigen::Vector2d along(std::sin(rw.heading_rad), std::cos(rw.heading_rad));
  const fdm::rt::Snapshot s =
      render::placed_snapshot(scene.terrain(), rw.centre_en_m - (0.5 * rw.length_m - 10.0) * along, 1.33, 92.0, 2.1);
  scene::FrameRequest r;
  r.view = view_named(view);
  if (argc > 3) r.local_time_h = std::atof(argv[3]);
  // The camera moves a little every frame (as bench_render's). The warm-up draws the same frames
  // first: a shader variant first seen in one of them is compiled (hundreds of millions of
  // instructions once) before the count starts.
  auto draw_frames = [&] {
    for (int k = 0; k < frames; ++k) {
      r.view_parameters.cockpit_yaw_deg = (k % 10) * 0.5;
      r.view_parameters.chase_distance_m = 16.0 + (k % 10) * 0.1;
      renderer.draw(scene, s, r);
    }
  };
  renderer.draw(scene, s, r);
  draw_frames();
  const double cpu0 = process_cpu_s();
  CALLGRIND_ZERO_STATS;
  CALLGRIND_START_INSTRUMENTATION;
  draw_frames();
  CALLGRIND_STOP_INSTRUMENTATION;
  CALLGRIND_DUMP_STATS_AT("frames");
  std::printf("%s: %d frames, %.1f ms process CPU per frame\n", view.c_str(), frames,
              1e3 * (process_cpu_s() - cpu0) / frames);
  return 0;
}
