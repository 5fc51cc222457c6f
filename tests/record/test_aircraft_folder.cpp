// The aircraft folder of a recording (fdm::record::aircraft_folder), which the renderer and the
// window draw a replay as: the folder of the header's vehicle file, found as the recorder wrote
// its path (absolute; relative to the current folder; relative to the recording's folder).
#include <gtest/gtest.h>

#include <fstream>

#include "fdm/record/session.h"
#include "fdm/scenario.h"
#include "fdm/vehicle_reader.h"
#include "fixtures.h"

namespace {

namespace fs = std::filesystem;

// Runs `body` in folder `dir`, then goes back.
template <class F>
void in_folder(const fs::path& dir, F&& body) {
  const fs::path back = fs::current_path();
  fs::current_path(dir);
  body();
  fs::current_path(back);
}

struct Tree {
  fs::path root = flightsim::test::temp_dir("aircraft-folder");
  Tree() {
    fs::create_directories(root / "aircraft" / "r44");
    std::ofstream(root / "aircraft" / "r44" / "aircraft.xml") << "<vehicle/>\n";
    fs::create_directories(root / "flights");
  }
  ~Tree() { fs::remove_all(root); }
};

fdm::record::RecordingHeader header_with(const fs::path& vehicle_file) {
  fdm::record::RecordingHeader h;
  h.vehicle_file = vehicle_file.string();
  return h;
}

TEST(AircraftFolder, AnAbsoluteVehicleFileIsItsFolder) {
  const Tree t;
  const auto folder = fdm::record::aircraft_folder(header_with(t.root / "aircraft" / "r44" / "aircraft.xml"), "/elsewhere/f.flrec");
  ASSERT_TRUE(folder);
  EXPECT_EQ(*folder, t.root / "aircraft" / "r44");
}

TEST(AircraftFolder, ARelativeOneIsFoundFromTheCurrentFolderThenFromTheRecordingsFolder) {
  const Tree t;
  // Recorded in the tree's root (`flightsim run` given a scenario path relative to it).
  const auto h = header_with("aircraft/../aircraft/r44/aircraft.xml");
  in_folder(t.root, [&] {
    const auto folder = fdm::record::aircraft_folder(h, "flights/f.flrec");
    ASSERT_TRUE(folder);
    EXPECT_EQ(*folder, fs::path("aircraft/r44"));
  });
  // Played from elsewhere, the recording beside the folder it was made in.
  in_folder(t.root / "flights", [&] {
    const auto folder = fdm::record::aircraft_folder(h, t.root / "f.flrec");
    ASSERT_TRUE(folder);
    EXPECT_EQ(*folder, t.root / "aircraft" / "r44");
  });
}

TEST(AircraftFolder, NoneWhenTheVehicleFileIsNowhere) {
  const Tree t;
  in_folder(t.root / "flights", [&] {
    EXPECT_FALSE(fdm::record::aircraft_folder(header_with("aircraft/r44/aircraft.xml"), "f.flrec"));
    EXPECT_FALSE(fdm::record::aircraft_folder(header_with(""), "f.flrec"));
    EXPECT_FALSE(fdm::record::aircraft_folder(header_with(t.root / "aircraft"), "f.flrec"));  // a folder, not a file
  });
}

TEST(Located, TheScenarioAndVehicleFilesAreFoundBesideTheRecordingFromAnotherFolder) {
  const Tree t;
  std::ofstream(t.root / "flights" / "hover.xml") << "<scenario/>\n";
  fdm::record::RecordingHeader h = header_with("../aircraft/r44/aircraft.xml");  // relative to flights/
  h.scenario_file = "hover.xml";
  in_folder(t.root, [&] {  // neither path is right from here; both are from the recording's folder
    const auto l = fdm::record::located(h, "flights/f.flrec");
    EXPECT_EQ(fs::path(l.vehicle_file), fs::path("flights/../aircraft/r44/aircraft.xml"));
    EXPECT_EQ(fs::path(l.scenario_file), fs::path("flights/hover.xml"));
    EXPECT_TRUE(fs::is_regular_file(l.vehicle_file));
  });
  in_folder(t.root / "aircraft", [&] {  // found nowhere: the recorded paths are kept, to be named
    const auto l = fdm::record::located(h, "f.flrec");
    EXPECT_EQ(l.vehicle_file, h.vehicle_file);
    EXPECT_EQ(l.scenario_file, h.scenario_file);
  });
}

TEST(Located, TheRecorderWritesAbsolutePathsSoAReplayWorksFromAnyFolder) {
  fdm::Scenario sc;
  fdm::record::RecordingHeader h;
  in_folder(FLIGHTSIM_DATA_DIR, [&] {
    sc = fdm::load_scenario("scenarios/c172/cruise.xml");  // a relative path
    h = fdm::record::header_for(sc, "scenarios/c172/cruise.xml", *fdm::load_vehicle(sc.vehicle_file));
  });
  EXPECT_TRUE(fs::path(h.scenario_file).is_absolute()) << h.scenario_file;
  EXPECT_TRUE(fs::path(h.vehicle_file).is_absolute()) << h.vehicle_file;
  EXPECT_EQ(fdm::record::check_vehicle_file(h), fdm::record::VehicleFileStatus::Matches);  // from here too
  EXPECT_TRUE(fs::equivalent(h.scenario_file, fs::path(FLIGHTSIM_DATA_DIR) / "scenarios/c172/cruise.xml"));
}

}  // namespace
