// A shader that does not compile is reported with its file and line, not drawn black in silence.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "render_fixture.h"

namespace flightsim::test {
namespace {

namespace fs = std::filesystem;

// The number of the first line of shaders/terrain.frag that starts with `text`.
int terrain_line_of(const std::string& text) {
  std::ifstream in(fs::path(FLIGHTSIM_SHADER_DIR) / "terrain.frag");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.rfind(text, 0) == 0) return n;
  ADD_FAILURE() << "terrain.frag has no line starting " << text;
  return 0;
}

// A copy of shaders/ in which line `broken` of terrain.frag is not GLSL.
fs::path broken_shader_dir(int broken) {
  const fs::path dir = fs::temp_directory_path() / ("flightsim_broken_shaders_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(FLIGHTSIM_SHADER_DIR))
    fs::copy_file(e.path(), dir / e.path().filename(), fs::copy_options::overwrite_existing);
  std::ifstream in(dir / "terrain.frag");
  std::ostringstream out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) out << (n == broken ? "this is not glsl;" : line) << "\n";
  in.close();
  std::ofstream(dir / "terrain.frag") << out.str();
  return dir;
}

// The error that drawing a small scene with the shaders of `dir` throws ("" for none).
std::string error_drawing_with(const fs::path& dir) {
  scene::SceneOptions o;
  o.shader_dir = dir;
  o.terrain.half_extent_m = 2000.0;  // a small world: only the shaders matter here
  o.trees = false;
  scene::Scene broken(o);
  try {
    renderer().draw(broken, on_threshold(broken), {});
  } catch (const scene::ShaderError& e) {
    return e.what();
  }
  return {};
}

TEST(RenderShaders, CompileErrorNamesTheFileAndLine) {
  const fs::path dir = broken_shader_dir(4);
  const std::string what = error_drawing_with(dir);
  EXPECT_NE(what.find((dir / "terrain.frag").string() + ":4:"), std::string::npos) << "error: '" << what << "'";
  fs::remove_all(dir);
}

// An error inside a block that only one variant compiles (#ifdef HAS_ROCK: tiles with rock, which
// this small world around the airfield has none of) is reported at start-up too, by its line.
TEST(RenderShaders, AnErrorInAVariantIsReportedByItsLine) {
  const int line = terrain_line_of("#ifdef HAS_ROCK") + 1;
  const fs::path dir = broken_shader_dir(line);
  const std::string what = error_drawing_with(dir);
  EXPECT_NE(what.find((dir / "terrain.frag").string() + ":" + std::to_string(line) + ":"), std::string::npos)
      << "error: '" << what << "'";
  EXPECT_NE(what.find("with HAS_ROCK defined"), std::string::npos) << what;
  fs::remove_all(dir);
}

// The renderer checks each scene it is given, even one built where a destroyed scene was (the same
// address: a renderer that remembered the scene by its address took it for the one it had checked).
TEST(RenderShaders, AScenePutWhereAnotherWasIsCheckedToo) {
  const fs::path dir = broken_shader_dir(4);
  scene::SceneOptions o;
  o.terrain.half_extent_m = 2000.0;
  o.trees = false;
  std::optional<scene::Scene> s(std::in_place, o);
  renderer().draw(*s, on_threshold(*s), {});
  const scene::Scene* first = &*s;
  o.shader_dir = dir;
  s.reset();
  s.emplace(o);
  ASSERT_EQ(&*s, first);  // the case this test is about
  EXPECT_THROW(renderer().draw(*s, on_threshold(*s), {}), scene::ShaderError);
  s.reset();
  fs::remove_all(dir);
}

TEST(RenderShaders, MissingShaderFileIsNamed) {
  scene::SceneOptions o;
  o.shader_dir = "/nonexistent/shaders";
  try {
    scene::Scene s(o);
    ADD_FAILURE() << "no error for a missing shader folder";
  } catch (const scene::ShaderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/shaders/common.glsl"), std::string::npos) << e.what();
  }
}

TEST(RenderShaders, TheShippedShadersCompile) {
  EXPECT_NO_THROW(renderer().draw(default_scene(), on_threshold(default_scene()), {}));
}

// The warm-up (every shader variant compiled ahead, drawn into a 16 x 16 px corner with nothing
// culled) leaves no trace: the frames after it are the frames without it, bit for bit (this
// Mesa renders deterministically), by day and at night. A viewport, cull mask or culling mode
// left as the warm-up set them would change them.
TEST(RenderShaders, AWarmUpLeavesTheNextFramesAsTheyWere) {
  for (double local_time_h : {12.0, 23.0}) {
    scene::FrameRequest r;
    r.local_time_h = local_time_h;
    const fdm::rt::Snapshot s = on_threshold(default_scene());
    const osg::ref_ptr<osg::Image> before = renderer().render(default_scene(), s, r);
    renderer().warm_up(default_scene(), s, r);
    const osg::ref_ptr<osg::Image> after = renderer().render(default_scene(), s, r);
    ASSERT_EQ(before->getTotalSizeInBytes(), after->getTotalSizeInBytes());
    EXPECT_EQ(0, std::memcmp(before->data(), after->data(), before->getTotalSizeInBytes())) << local_time_h << " h";
    // Not a blank picture: the sky at the top is not the ground at the bottom.
    const Rgb top = pixel(*after, kWidth / 2, 5), bottom = pixel(*after, kWidth / 2, kHeight - 5);
    EXPECT_NE(top.r * 65536 + top.g * 256 + top.b, bottom.r * 65536 + bottom.g * 256 + bottom.b) << local_time_h << " h";
  }
}

}  // namespace
}  // namespace flightsim::test
