// The mapping file: round trip, strict validation with clear messages, the corrupt-file path and
// the XDG location.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fdm/file_error.h"
#include "flightsim/input/mapping_file.h"

namespace {

using namespace flightsim::input;
namespace fs = std::filesystem;

const std::string kGuid = "030000006d04000015c2000010010000";
const std::string kPadGuid = "030000005e0400008e02000014010000";

// A fresh directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("flightsim-input-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

MappingSet sample_set() {
  MappingSet set;
  DeviceMapping stick = default_mapping({kGuid, "Extreme 3D", DeviceKind::Joystick, JoystickType::FlightStick, 4, 12, 1});
  stick.axes[1].curve = {true, 0.07, 0.35};
  stick.axes[1].calibration = {-31000, 250, 32100};
  set.set(stick);
  set.set(default_mapping({kPadGuid, "Xbox 360 Controller", DeviceKind::Controller, JoystickType::GameController, 6, 11, 1}));
  set.set(default_mapping({std::string(32, 'e'), "", DeviceKind::Joystick, JoystickType::Throttle, 3, 4, 0}));
  return set;
}

TEST(MappingFile, FormatThenParseGivesTheSameSet) {
  const MappingSet set = sample_set();
  const std::string text = format_mappings(set);
  const MappingSet back = parse_mappings(text, "input.xml");
  EXPECT_EQ(back, set);
  EXPECT_EQ(format_mappings(back), text);
  // Human-readable: controller inputs by SDL's names, joystick inputs by index.
  EXPECT_NE(text.find("<axis name=\"leftx\" action=\"roll\""), std::string::npos) << text;
  EXPECT_NE(text.find("<hat index=\"0\" direction=\"up\" action=\"trim_down\""), std::string::npos) << text;
}

TEST(MappingFile, SaveThenLoadRoundTripsThroughTheDisk) {
  TempDir dir;
  const fs::path file = dir.path() / "sub" / "input.xml";  // the directory is created
  save_mappings(sample_set(), file);
  const LoadResult r = load_mappings(file);
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(r.mappings, sample_set());
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST(MappingFile, AbsentFileMeansDefaultsWithoutAnError) {
  TempDir dir;
  const LoadResult r = load_mappings(dir.path() / "input.xml");
  EXPECT_EQ(r.error, "");
  EXPECT_TRUE(r.mappings.devices().empty());
  EXPECT_TRUE(r.set_aside.empty());
}

TEST(MappingFile, ACorruptFileIsSetAsideAndDefaultsAreUsed) {
  TempDir dir;
  const fs::path file = dir.path() / "input.xml";
  const std::string bad = "<input version=\"1\">\n  <device guid=\"" + kGuid + "\" kind=\"joystick\">\n"
                          "    <axis index=\"1\" action=\"pitch\" dead_zone=\"lots\"/>\n  </device>\n</input>\n";
  write(file, bad);
  const LoadResult r = load_mappings(file);
  EXPECT_TRUE(r.mappings.devices().empty());
  EXPECT_NE(r.error.find(file.string() + ":3: <axis>: expected dead_zone = a number from 0 to 0.9, found \"lots\""),
            std::string::npos) << r.error;
  ASSERT_FALSE(r.set_aside.empty());
  EXPECT_EQ(r.set_aside.parent_path(), dir.path());
  EXPECT_NE(r.set_aside.filename().string().find("input.xml.corrupt-"), std::string::npos);
  EXPECT_EQ(read(r.set_aside), bad);  // not lost
  EXPECT_FALSE(fs::exists(file));

  write(file, "<input");  // corrupt again: a second name, the first copy kept
  const LoadResult r2 = load_mappings(file);
  EXPECT_NE(r2.set_aside, r.set_aside);
  EXPECT_TRUE(fs::exists(r.set_aside));
  EXPECT_TRUE(fs::exists(r2.set_aside));
}

struct BadCase {
  const char* what;
  std::string body;       // inside <input version="1">
  std::string expected;   // a part of the message: line, element, expected, found
};

// parse_mappings must reject `xml` with a message that contains `expected`.
void expect_error(const std::string& xml, const std::string& expected, const std::string& what) {
  try {
    parse_mappings(xml, "input.xml");
    ADD_FAILURE() << what << ": accepted";
  } catch (const fdm::FileError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << what << ": " << e.what();
    EXPECT_EQ(e.file(), "input.xml");
  }
}

std::string device(const std::string& kind, const std::string& children) {
  return "\n<device guid=\"" + kGuid + "\" kind=\"" + kind + "\">\n" + children + "\n</device>\n";
}

TEST(MappingFile, BadContentGivesAClearError) {
  const std::vector<BadCase> cases = {
      {"unknown action", device("joystick", "<axis index=\"0\" action=\"banana\"/>"),
       "input.xml:3: <axis>: expected action = an axis action (pitch, roll"},
      {"button action on an axis", device("joystick", "<axis index=\"0\" action=\"pause\"/>"), "found \"pause\""},
      {"axis action on a button", device("joystick", "<button index=\"0\" action=\"pitch\"/>"),
       "<button>: expected action = a button action"},
      {"index out of range", device("joystick", "<button index=\"500\" action=\"pause\"/>"),
       "expected index = a whole number from 0 to 127, found \"500\""},
      {"index not a number", device("joystick", "<button index=\"1x\" action=\"pause\"/>"), "found \"1x\""},
      {"missing index", device("joystick", "<button action=\"pause\"/>"), "expected attribute index, found none"},
      {"name on a joystick", device("joystick", "<axis name=\"leftx\" action=\"roll\"/>"), "a joystick's inputs are numbered"},
      {"index on a controller", device("controller", "<axis index=\"0\" action=\"roll\"/>"), "a controller's inputs are named"},
      {"unknown controller axis", device("controller", "<axis name=\"wheel\" action=\"roll\"/>"),
       "expected name = a controller axis name"},
      {"hat on a controller", device("controller", "<hat index=\"0\" direction=\"up\" action=\"pause\"/>"), "<hat>: expected axis or button"},
      {"bad hat direction", device("joystick", "<hat index=\"0\" direction=\"north\" action=\"pause\"/>"),
       "expected direction = up, right, down or left, found \"north\""},
      {"dead zone too large", device("joystick", "<axis index=\"0\" action=\"roll\" dead_zone=\"0.95\"/>"),
       "expected dead_zone = a number from 0 to 0.9, found \"0.95\""},
      {"expo not finite", device("joystick", "<axis index=\"0\" action=\"roll\" expo=\"nan\"/>"), "found \"nan\""},
      {"bad boolean", device("joystick", "<axis index=\"0\" action=\"roll\" invert=\"yes\"/>"),
       "expected invert = true or false, found \"yes\""},
      {"centre outside the range", device("joystick", "<axis index=\"0\" action=\"roll\" min=\"0\" centre=\"0\" max=\"100\"/>"),
       "expected min < centre < max for a centred action, found 0, 0, 100"},
      {"min above max", device("joystick", "<axis index=\"0\" action=\"throttle\" min=\"10\" max=\"5\"/>"), "expected min < max"},
      {"unknown attribute", device("joystick", "<axis index=\"0\" action=\"roll\" deadzone=\"0.1\"/>"),
       "found attribute \"deadzone\""},
      {"unknown element", device("joystick", "<slider index=\"0\"/>"), "<slider>: expected axis, button or hat inside <device>"},
      {"bad guid", "\n<device guid=\"xyz\" kind=\"joystick\"/>", "input.xml:2: <device>: expected guid = 32 hexadecimal digits"},
      {"missing kind", "\n<device guid=\"" + kGuid + "\"/>", "expected attribute kind, found none"},
      {"bad kind", "\n<device guid=\"" + kGuid + "\" kind=\"wheel\"/>", "expected kind = joystick or controller"},
      {"guid twice", device("joystick", "") + device("joystick", ""), "expected each guid once"},
      {"other element at the top", "\n<keyboard/>", "<keyboard>: expected <device> inside <input>"},
  };
  for (const BadCase& c : cases) expect_error("<input version=\"1\">" + c.body + "</input>", c.expected, c.what);
}

TEST(MappingFile, BadDocumentsGiveAClearError) {
  const std::pair<std::string, std::string> cases[] = {
      {"", "input.xml: expected well-formed XML"},
      {"<input version=\"1\">", "expected well-formed XML"},
      {"<mappings/>", "<mappings>: expected <input> as the root element"},
      {"<input/>", "<input>: expected attribute version, found none"},
      {"<input version=\"2\"/>", "expected version = a whole number from 1 to 1, found \"2\""},
  };
  for (const auto& [xml, expected] : cases) expect_error(xml, expected, xml);
}

TEST(MappingFile, GuidsAreMatchedWhateverTheirCase) {
  std::string upper = kGuid;
  for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
  const MappingSet set = parse_mappings("<input version=\"1\"><device guid=\"" + upper + "\" kind=\"joystick\"/></input>", "f");
  EXPECT_NE(set.find(kGuid), nullptr);
}

TEST(MappingSet, SavedMappingsWinUntilReset) {
  MappingSet set = sample_set();
  const DeviceInfo stick{kGuid, "Extreme 3D", DeviceKind::Joystick, JoystickType::FlightStick, 4, 12, 1};
  EXPECT_EQ(set.mapping_for(stick).axes[1].curve.expo, 0.35);
  DeviceInfo as_controller = stick;  // SDL learnt a controller mapping for it: the saved one no longer fits
  as_controller.kind = DeviceKind::Controller;
  EXPECT_EQ(set.mapping_for(as_controller), default_mapping(as_controller));
  EXPECT_TRUE(set.reset(kGuid));
  EXPECT_FALSE(set.reset(kGuid));
  EXPECT_EQ(set.mapping_for(stick), default_mapping(stick));
}

TEST(MappingFile, TheExampleInTheDocumentationIsValid) {
  const std::string doc = read(FLIGHTSIM_INPUT_DOC);
  const auto marker = doc.find("<!-- example mapping file");
  ASSERT_NE(marker, std::string::npos);
  const auto begin = doc.find("```xml\n", marker);
  const auto end = doc.find("```", begin + 7);
  ASSERT_NE(end, std::string::npos);
  const MappingSet set = parse_mappings(doc.substr(begin + 7, end - begin - 7), "docs/input.md");
  ASSERT_EQ(set.devices().size(), 2u);
  const DeviceMapping* pad = set.find(kPadGuid);
  ASSERT_NE(pad, nullptr);
  EXPECT_EQ(pad->kind, DeviceKind::Controller);
  EXPECT_EQ(pad->axes[2].axis, 5);  // righttrigger
  EXPECT_EQ(pad->axes[2].calibration.raw_min, 0);
  EXPECT_EQ(set.find(kGuid)->axes[1].calibration.raw_centre, 250);
}

TEST(MappingFile, TheFuzzSeedsAreValidFiles) {
  for (const char* seed : {"seed-three-devices.xml", "seed-every-action.xml", "edge-extremes.xml"}) {
    const fs::path p = fs::path(FLIGHTSIM_INPUT_CORPUS_DIR) / seed;
    EXPECT_NO_THROW(parse_mappings(read(p), p)) << seed;
  }
  const fs::path p = fs::path(FLIGHTSIM_INPUT_CORPUS_DIR) / "seed-every-action.xml";
  const MappingSet set = parse_mappings(read(p), p);
  EXPECT_EQ(set.devices()[0].axes.size(), std::size_t(kAxisActionCount));
  EXPECT_EQ(set.devices()[0].buttons.size(), std::size_t(kButtonActionCount));
  EXPECT_EQ(set.devices()[0].name, "All & every <action>");
}

TEST(MappingFile, PathFollowsXdgConfigHome) {
  const char* old_xdg = std::getenv("XDG_CONFIG_HOME");
  const std::string saved = old_xdg ? old_xdg : "";
  ::setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
  EXPECT_EQ(default_mapping_path(), fs::path("/tmp/xdg-test/flightsim/input.xml"));
  ::setenv("XDG_CONFIG_HOME", "relative/dir", 1);  // not absolute: ignored, as the specification says
  const char* home = std::getenv("HOME");
  ASSERT_NE(home, nullptr);
  EXPECT_EQ(default_mapping_path(), fs::path(home) / ".config/flightsim/input.xml");
  ::unsetenv("XDG_CONFIG_HOME");
  EXPECT_EQ(default_mapping_path(), fs::path(home) / ".config/flightsim/input.xml");
  if (old_xdg) ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
}

}  // namespace
