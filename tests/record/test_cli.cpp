// The recording commands, called as functions: a recorded run of a scenario, then verify, info
// and the three exports, each read back (CSV parsed, ACMI lines, KML through tinyxml2).
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <charconv>
#include <fstream>
#include <sstream>

#include "fdm/record/writer.h"
#include "fdm/record/session.h"
#include "fdm/vehicle_reader.h"
#include "fixtures.h"
#include "record_cli.h"
#include "support/refdata.h"

namespace {

using flightsim::test::temp_dir;

// The damped NASA brick tumbling from 60000 ft for `duration` seconds (brick_60s.xml, shorter).
std::filesystem::path write_scenario(const std::filesystem::path& dir, double duration_s) {
  const auto vehicle = flightsim::test::data_dir() / "aircraft/nasa_brick_damped/aircraft.xml";
  const auto file = dir / "brick.xml";
  std::ofstream(file) << "<?xml version=\"1.0\"?>\n<scenario name=\"brick for the recording tests\">\n"
                      << "  <vehicle file=\"" << vehicle.string() << "\"/>\n  <earth model=\"wgs84_rotating\"/>\n"
                      << "  <environment><isa_offset unit=\"K\">5</isa_offset></environment>\n"
                      << "  <initial_state>\n    <latitude unit=\"deg\">37.6</latitude>\n"
                      << "    <longitude unit=\"deg\">-122.4</longitude>\n    <altitude unit=\"ft\">60000</altitude>\n"
                      << "    <velocity_ned unit=\"ft/s\">100 20 0</velocity_ned>\n"
                      << "    <attitude unit=\"deg\"><roll>5</roll><pitch>10</pitch><heading>30</heading></attitude>\n"
                      << "    <body_rates unit=\"deg/s\">10 20 30</body_rates>\n  </initial_state>\n"
                      << "  <run><duration unit=\"s\">" << duration_s << "</duration><step unit=\"s\">0.01</step>"
                      << "<output_interval unit=\"s\">0.1</output_interval></run>\n</scenario>\n";
  return file;
}

struct RecordedFlight {
  std::filesystem::path dir, scenario, recording;
  std::vector<fdm::TrajectoryPoint> samples;  // what run_recorded handed to its sample sink
};

RecordedFlight recorded_run(const std::string& name, double duration_s, bool realtime = false) {
  RecordedFlight r;
  r.dir = temp_dir(name);
  r.scenario = write_scenario(r.dir, duration_s);
  r.recording = r.dir / "flight.flrec";
  const fdm::Scenario sc = fdm::load_scenario(r.scenario);
  std::ostringstream out, err;
  const auto run = flightsim::run_recorded(sc, r.scenario, fdm::load_vehicle(sc.vehicle_file), r.recording, realtime,
                                           [&](const fdm::TrajectoryPoint& p) { r.samples.push_back(p); }, out, err);
  EXPECT_TRUE(run.recorded) << err.str();
  EXPECT_EQ(run.bytes, std::filesystem::file_size(r.recording));
  EXPECT_EQ(run.sim.step_count(), sc.step_count());
  return r;
}

int call(int (*command)(std::span<const std::string_view>, std::ostream&, std::ostream&),
         std::vector<std::string> args, std::string& out, std::string& err) {
  std::vector<std::string_view> views(args.begin(), args.end());
  std::ostringstream o, e;
  const int code = command(views, o, e);
  out = o.str();
  err = e.str();
  return code;
}

std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<double> parse_row(const std::string& line) {
  std::vector<double> v;
  const char* p = line.data();
  const char* end = p + line.size();
  while (p < end) {
    double x = 0.0;
    const auto r = std::from_chars(p, end, x);
    EXPECT_EQ(r.ec, std::errc()) << line;
    v.push_back(x);
    p = r.ptr + (r.ptr < end ? 1 : 0);
  }
  return v;
}

// The run's samples are those of the plain offline run, bit for bit: recording changes nothing.
TEST(RecordCli, ARecordedRunIsTheRunAndVerifiesBitForBit) {
  const RecordedFlight r = recorded_run("verify", 3.0);
  const fdm::Scenario sc = fdm::load_scenario(r.scenario);
  std::vector<fdm::TrajectoryPoint> plain;
  fdm::run_scenario(sc, fdm::load_vehicle(sc.vehicle_file), [&](const fdm::TrajectoryPoint& p) { plain.push_back(p); });
  ASSERT_EQ(r.samples.size(), plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i)
    EXPECT_EQ(std::memcmp(&r.samples[i], &plain[i], sizeof plain[i]), 0) << "sample " << i;

  std::string out, err;
  EXPECT_EQ(call(flightsim::verify_command, {r.recording.string()}, out, err), 0) << err;
  EXPECT_NE(out.find("301 frames re-simulated, identical bit for bit"), std::string::npos) << out;
  EXPECT_EQ(err, "");
  std::filesystem::remove_all(r.dir);
}

// A scenario that starts trimmed (shaft speed given), loaded to 2400 lb and flown by its events:
// the recording holds the trimmed start in its header, the run is run_scenario's bit for bit, and
// verify re-simulates it.
TEST(RecordCli, ATrimmedLoadedEventFlownScenarioVerifies) {
  const std::filesystem::path dir = temp_dir("trimmed");
  const std::filesystem::path scenario = std::string(FLIGHTSIM_DATA_DIR) + "/scenarios/c172/stall.xml";
  fdm::Scenario sc = fdm::load_scenario(scenario);
  sc.duration_s = 5.0;  // the throttle ramp and the holds engage within it
  ASSERT_GT(sc.initial.component_states.size(), 0);
  std::vector<fdm::TrajectoryPoint> recorded, plain;
  std::ostringstream o, e;
  const auto run = flightsim::run_recorded(sc, scenario, fdm::load_scenario_vehicle(sc), dir / "t.flrec", false,
                                           [&](const fdm::TrajectoryPoint& p) { recorded.push_back(p); }, o, e);
  ASSERT_TRUE(run.recorded) << e.str();
  fdm::run_scenario(sc, fdm::load_scenario_vehicle(sc), [&](const fdm::TrajectoryPoint& p) { plain.push_back(p); });
  ASSERT_EQ(recorded.size(), plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i)
    EXPECT_EQ(std::memcmp(&recorded[i], &plain[i], sizeof plain[i]), 0) << "sample " << i;
  std::string out, err;
  EXPECT_EQ(call(flightsim::verify_command, {(dir / "t.flrec").string()}, out, err), 0) << out << err;
  EXPECT_NE(out.find("1001 frames re-simulated, identical bit for bit"), std::string::npos) << out;
  std::filesystem::remove_all(dir);
}

TEST(RecordCli, ARealTimeRecordedRunVerifies) {
  const RecordedFlight r = recorded_run("realtime", 0.5, true);
  std::string out, err;
  EXPECT_EQ(call(flightsim::verify_command, {r.recording.string()}, out, err), 0) << out << err;
  EXPECT_NE(out.find("51 frames re-simulated, identical bit for bit"), std::string::npos) << out;
  std::filesystem::remove_all(r.dir);
}

// A recording whose frame 10 is off by 1e-9 m/s: verify names that step and fails.
TEST(RecordCli, VerifyReportsTheFirstDivergence) {
  const auto dir = temp_dir("diverge");
  const auto scenario = write_scenario(dir, 0.5);
  const fdm::Scenario sc = fdm::load_scenario(scenario);
  const auto vehicle = fdm::load_vehicle(sc.vehicle_file);
  fdm::record::FileSink sink(dir / "bad.flrec");
  const auto h = fdm::record::header_for(sc, scenario, *vehicle);
  fdm::record::RecordingWriter w(sink, h);
  fdm::Simulation sim = fdm::record::simulation_of(h, vehicle);
  for (std::uint64_t k = 0; k <= 20; ++k) {
    if (k) sim.step();
    fdm::rt::StepRecord s{k, k, {}, fdm::rt::to_plain(sim.state())};
    if (k == 10) s.state.vel_body_mps[2] += 1e-9;
    w.add(s);
  }
  ASSERT_TRUE(w.seal());
  std::string out, err;
  EXPECT_EQ(call(flightsim::verify_command, {(dir / "bad.flrec").string()}, out, err), 1);
  EXPECT_NE(out.find("DIVERGES at step 10 (t = 0.1 s) after 10 identical frames: vel_body_mps[2]"), std::string::npos) << out;
  EXPECT_NE(err.find("no end record"), std::string::npos) << err;
  std::filesystem::remove_all(dir);
}

TEST(RecordCli, InfoTellsAircraftDurationSizeAndChecksums) {
  const RecordedFlight r = recorded_run("info", 1.0);
  std::string out, err;
  EXPECT_EQ(call(flightsim::info_command, {r.recording.string()}, out, err), 0) << err;
  EXPECT_NE(out.find("aircraft   NASA"), std::string::npos) << out;
  EXPECT_NE(out.find("(unchanged)"), std::string::npos) << out;
  EXPECT_NE(out.find("duration   1 s, 101 frames, step 0.01 s (100 Hz)"), std::string::npos) << out;
  EXPECT_NE(out.find("chunks good, 0 bad, closed normally"), std::string::npos) << out;

  std::filesystem::resize_file(r.recording, std::filesystem::file_size(r.recording) - 10);
  EXPECT_EQ(call(flightsim::info_command, {r.recording.string()}, out, err), 1);
  EXPECT_NE(out.find("file cut short"), std::string::npos) << out;
  EXPECT_NE(err.find("flightsim: warning: " + r.recording.string() + ": offset "), std::string::npos) << err;
  std::filesystem::remove_all(r.dir);
}

TEST(RecordCli, CsvExportHasTheColumnsAndRowsOfRun) {
  const RecordedFlight r = recorded_run("csv", 2.0);
  const auto csv = r.dir / "out.csv";
  std::string out, err;
  ASSERT_EQ(call(flightsim::export_command, {r.recording.string(), "--format", "csv", "-o", csv.string()}, out, err), 0) << err;
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  std::string header;
  for (auto c : fdm::kTrajectoryColumns) header += (header.empty() ? "" : ",") + std::string(c);
  EXPECT_EQ(line, header);
  std::size_t n = 0;
  for (; std::getline(in, line); ++n) {
    ASSERT_LT(n, r.samples.size());
    const auto row = parse_row(line);
    const auto want = fdm::as_array(r.samples[n]);
    ASSERT_EQ(row.size(), want.size());
    for (std::size_t c = 0; c < row.size(); ++c) EXPECT_EQ(row[c], want[c]) << "row " << n << " " << fdm::kTrajectoryColumns[c];
  }
  EXPECT_EQ(n, r.samples.size());  // t = 0 and every output interval, like run
  std::filesystem::remove_all(r.dir);
}

TEST(RecordCli, AcmiExportHasTheHeaderAndThePositions) {
  const RecordedFlight r = recorded_run("acmi", 1.0);
  const auto acmi = r.dir / "out.acmi";
  std::string out, err;
  ASSERT_EQ(call(flightsim::export_command, {r.recording.string(), "--format", "acmi", "-o", acmi.string()}, out, err), 0) << err;
  std::istringstream in(slurp(acmi));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_GE(lines.size(), 5u);
  EXPECT_EQ(lines[0], "FileType=text/acmi/tacview");
  EXPECT_EQ(lines[1], "FileVersion=2.1");
  EXPECT_EQ(lines[2].rfind("0,ReferenceTime=20", 0), 0u) << lines[2];
  EXPECT_EQ(lines[3], "#0");
  // "1,T=lon|lat|alt|roll|pitch|yaw,..." of the first sample, in the shortest exact digits.
  ASSERT_EQ(lines[4].rfind("1,T=", 0), 0u);
  const std::string t = lines[4].substr(4, lines[4].find(',', 4) - 4);
  std::vector<double> v;
  for (std::size_t a = 0, b; a <= t.size(); a = b + 1) {
    b = std::min(t.find('|', a), t.size());
    v.push_back(std::stod(t.substr(a, b - a)));
  }
  const auto& p = r.samples[0];
  EXPECT_EQ(v, (std::vector<double>{p.longitude_deg, p.latitude_deg, p.altitude_m, p.roll_deg, p.pitch_deg, p.heading_deg}));
  EXPECT_NE(lines[4].find(",Type=Air+FixedWing,Name="), std::string::npos);
  EXPECT_EQ(std::count(lines.begin(), lines.end(), "#0.5"), 1);  // a frame every output interval
  std::filesystem::remove_all(r.dir);
}

TEST(RecordCli, KmlExportIsAWellFormedTrackWithTheAttitude) {
  const RecordedFlight r = recorded_run("kml", 1.0);
  const auto kml = r.dir / "out.kml";
  std::string out, err;
  ASSERT_EQ(call(flightsim::export_command, {r.recording.string(), "--format", "kml", "-o", kml.string(), "--interval", "0.2"},
                 out, err), 0) << err;
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(kml.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const auto* root = doc.RootElement();
  ASSERT_STREQ(root->Name(), "kml");
  EXPECT_STREQ(root->Attribute("xmlns"), "http://www.opengis.net/kml/2.2");
  EXPECT_STREQ(root->Attribute("xmlns:gx"), "http://www.google.com/kml/ext/2.2");
  const auto* track = root->FirstChildElement("Document")->FirstChildElement("Placemark")->FirstChildElement("gx:Track");
  ASSERT_NE(track, nullptr);
  EXPECT_STREQ(track->FirstChildElement("altitudeMode")->GetText(), "absolute");
  auto count = [&](const char* name) {
    int n = 0;
    for (auto* e = track->FirstChildElement(name); e; e = e->NextSiblingElement(name)) ++n;
    return n;
  };
  EXPECT_EQ(count("when"), 6);  // 0, 0.2, ..., 1.0 s
  EXPECT_EQ(count("gx:coord"), 6);
  EXPECT_EQ(count("gx:angles"), 6);
  ASSERT_NE(track->FirstChildElement("Model"), nullptr);
  std::istringstream coord(track->FirstChildElement("gx:coord")->GetText()), angles(track->FirstChildElement("gx:angles")->GetText());
  double lon, lat, alt, heading, tilt, roll;
  coord >> lon >> lat >> alt;
  angles >> heading >> tilt >> roll;
  const auto& p = r.samples[0];
  EXPECT_EQ(lon, p.longitude_deg);
  EXPECT_EQ(lat, p.latitude_deg);
  EXPECT_EQ(alt, p.altitude_m);
  EXPECT_EQ(heading, p.heading_deg);
  EXPECT_EQ(tilt, p.pitch_deg);
  EXPECT_EQ(roll, p.roll_deg);
  std::filesystem::remove_all(r.dir);
}

TEST(RecordCli, BadArgumentsAndFilesAreClearErrors) {
  std::string out, err;
  EXPECT_EQ(call(flightsim::export_command, {"x.flrec", "-o", "y"}, out, err), 2);
  EXPECT_NE(err.find("export: expected --format csv|acmi|kml"), std::string::npos) << err;
  EXPECT_EQ(call(flightsim::export_command, {"x.flrec", "--format", "gpx", "-o", "y"}, out, err), 2);
  EXPECT_NE(err.find("expected csv, acmi or kml, found 'gpx'"), std::string::npos) << err;
  EXPECT_EQ(call(flightsim::verify_command, {}, out, err), 2);
  EXPECT_EQ(call(flightsim::info_command, {"/nonexistent/f.flrec"}, out, err), 1);
  EXPECT_NE(err.find("/nonexistent/f.flrec: expected a readable recording"), std::string::npos) << err;
  EXPECT_FALSE(flightsim::record_command("run", {}, std::cout, std::cerr).has_value());
}

TEST(RecordCli, AnUnwritableRecordingStopsTheRecordingNotTheRun) {
  const auto dir = temp_dir("unwritable-run");
  const auto scenario = write_scenario(dir, 0.5);
  const fdm::Scenario sc = fdm::load_scenario(scenario);
  std::ostringstream out, err;
  const auto run = flightsim::run_recorded(sc, scenario, fdm::load_vehicle(sc.vehicle_file), "/nonexistent/f.flrec", false,
                                           {}, out, err);
  EXPECT_FALSE(run.recorded);
  EXPECT_EQ(run.sim.step_count(), 50u);
  EXPECT_NE(err.str().find("recording stopped: /nonexistent/f.flrec: cannot create: No such file or directory"),
            std::string::npos) << err.str();
  std::filesystem::remove_all(dir);
}

}  // namespace
