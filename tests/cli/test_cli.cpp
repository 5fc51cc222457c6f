// The flightsim command line: conventions (--help, --version, exit 2 on bad arguments), the
// headless commands and their exact CSV headers.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "support/refdata.h"

namespace {

struct Result {
  int code;
  std::string out, err;
};

Result cli(std::vector<std::string> args) {
  args.insert(args.begin(), "flightsim");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  const int code = flightsim::run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

std::vector<double> row(const std::string& line) {
  std::vector<double> v;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) v.push_back(std::stod(cell));
  return v;
}

std::filesystem::path scenario(const std::string& name) {
  return flightsim::test::data_dir() / "scenarios" / "nasa" / name;
}

TEST(Cli, HelpAndVersion) {
  const Result help = cli({"--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("usage: flightsim"), std::string::npos);
  const Result version = cli({"--version"});
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.out, std::string("flightsim ") + FLIGHTSIM_VERSION + "\n");
}

TEST(Cli, BadArgumentsPrintUsageAndExit2) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {}, {"fly"}, {"atmosphere"}, {"atmosphere", "ten"}, {"atmosphere", "90000"}, {"geodetic", "1", "2"},
           {"geodetic", "91", "0", "0"}, {"ecef", "1", "2", "x"}, {"run"}, {"run", "a.xml", "b.xml"},
           {"run", "a.xml", "--out"}, {"run", "a.xml", "--fast"}, {"demo", "extra"}}) {
    const Result r = cli(args);
    EXPECT_EQ(r.code, 2) << "arguments: " << testing::PrintToString(args);
    EXPECT_NE(r.err.find("usage: flightsim"), std::string::npos);
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(Cli, AtmosphereHeaderAndSeaLevel) {
  const Result r = cli({"atmosphere", "0", "11000"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto l = lines(r.out);
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0],
            "altitude_m,temperature_K,pressure_Pa,density_kg_m3,speed_of_sound_mps,dynamic_viscosity_Pa_s,"
            "kinematic_viscosity_m2_s");
  const auto sl = row(l[1]);
  // US76 sea level, by definition: 288.15 K and 101325 Pa; 1.2250 kg/m^3 and 340.29 m/s to the
  // digits the standard tabulates.
  EXPECT_DOUBLE_EQ(sl[1], 288.15);
  EXPECT_DOUBLE_EQ(sl[2], 101325.0);
  EXPECT_NEAR(sl[3], 1.2250, 5e-5);
  EXPECT_NEAR(sl[4], 340.294, 1e-3);
}

TEST(Cli, AtmosphereGeopotentialOption) {
  const Result geometric = cli({"atmosphere", "11019.1"});
  const Result geopotential = cli({"atmosphere", "--geopotential", "11000"});
  ASSERT_EQ(geopotential.code, 0);
  // 11000 m geopotential is 11019.1 m geometric (r0 = 6356.766 km): same temperature to 1e-3 K.
  EXPECT_NEAR(row(lines(geometric.out)[1])[1], row(lines(geopotential.out)[1])[1], 1e-3);
  EXPECT_DOUBLE_EQ(row(lines(geopotential.out)[1])[1], 216.65);
}

TEST(Cli, GeodeticAndEcefRoundTripWithFullPrecision) {
  const Result fwd = cli({"geodetic", "0", "0", "9144"});
  ASSERT_EQ(fwd.code, 0) << fwd.err;
  ASSERT_EQ(lines(fwd.out)[0], "x_m,y_m,z_m");
  const auto xyz = row(lines(fwd.out)[1]);
  EXPECT_DOUBLE_EQ(xyz[0], 6387281.0);  // a + 30000 ft: the NESC case-1 initial ECEF X

  const Result inv = cli({"ecef", "2e6", "3e6", "5.244e6"});
  ASSERT_EQ(inv.code, 0) << inv.err;
  ASSERT_EQ(lines(inv.out)[0], "latitude_deg,longitude_deg,altitude_m");
  const std::string cells = lines(inv.out)[1];
  // 17 significant digits, so a double survives the round trip through text.
  EXPECT_NE(cells.find("331.41724614"), std::string::npos) << cells;  // SOFA gc2gd height
}

TEST(Cli, RunWritesTheDocumentedColumnsAndRows) {
  const auto csv = std::filesystem::temp_directory_path() / "flightsim_cli_test_run.csv";
  std::filesystem::remove(csv);
  const Result r = cli({"run", scenario("atmos_01.xml").string(), "--out", csv.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("simulated  30 s in 3000 RK4 steps"), std::string::npos) << r.out;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  const std::string required =
      "time_s,latitude_deg,longitude_deg,altitude_m,x_ecef_m,y_ecef_m,z_ecef_m,vn_mps,ve_mps,vd_mps,roll_deg,"
      "pitch_deg,heading_deg,p_dps,q_dps,r_dps,tas_mps,alpha_deg,beta_deg,mach";
  EXPECT_EQ(header.substr(0, required.size()), required);
  int rows = 0;
  for (std::string l; std::getline(in, l);) ++rows;
  EXPECT_EQ(rows, 301);  // 0 to 30 s every 0.1 s
  EXPECT_FALSE(std::filesystem::exists(csv.string() + ".part"));
  std::filesystem::remove(csv);
}

TEST(Cli, RunReportsAMissingFileAndKeepsAnExistingOutput) {
  const auto csv = std::filesystem::temp_directory_path() / "flightsim_cli_test_keep.csv";
  { std::ofstream(csv) << "precious\n"; }
  const Result r = cli({"run", "/nonexistent/scenario.xml", "--out", csv.string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("/nonexistent/scenario.xml"), std::string::npos) << r.err;
  std::ifstream in(csv);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "precious");
  std::filesystem::remove(csv);
}

// The trim command names a helicopter's own columns. In a hover out of ground effect the governor
// holds the rotor at 102 % of 400 rpm (408 rpm, its set point) and the main rotor takes most of
// the power (docs/validation.md, R44).
TEST(Cli, TrimOfTheR44InAHoverPrintsTheRotorsColumns) {
  const Result r = cli({"trim", "--aircraft", "r44", "--tas-mps", "0", "--climb-mps", "0"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::map<std::string, double> kv;
  for (const std::string& l : lines(r.out))
    if (const auto eq = l.find('='); eq != std::string::npos && l.substr(0, eq) != "converged")
      if (l.find_first_not_of("-+.0123456789e", eq + 1) == std::string::npos) kv[l.substr(0, eq)] = std::stod(l.substr(eq + 1));
  EXPECT_NE(r.out.find("converged=true"), std::string::npos) << r.out;
  for (const char* key : {"collective", "cyclic_long", "cyclic_lat", "pedal", "rotor_rpm", "main_rotor_power_w",
                          "tail_rotor_power_w"})
    EXPECT_TRUE(kv.count(key)) << "no " << key << " in\n" << r.out;
  EXPECT_NEAR(kv["rotor_rpm"], 408.0, 0.5);  // the governor's set point, to its steady error
  EXPECT_GT(kv["main_rotor_power_w"], 5.0 * kv["tail_rotor_power_w"]);
}

std::string contents(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The program that ships, `flightsim`, has the FDM library link-time optimized into it in Release
// builds (fdm/CMakeLists.txt, FLIGHTSIM_LTO), where these tests link the library's ordinary code:
// the two must fly the same bits. The CSV's 17 significant digits give every double back exactly,
// so equal files mean equal samples, every column of every row. In other builds both are the same
// code and this holds trivially.
TEST(Cli, TheShippedProgramFliesTheSameBitsAsTheTestedLibrary) {
  const auto dir = std::filesystem::temp_directory_path();
  for (const char* name : {"c172/cruise.xml", "r44/autorotation.xml", "nasa/atmos_03.xml"}) {
    SCOPED_TRACE(name);
    const std::string file = (flightsim::test::data_dir() / "scenarios" / name).string();
    const auto tested = dir / "flightsim_cli_tested.csv", shipped = dir / "flightsim_cli_shipped.csv";
    ASSERT_EQ(cli({"run", file, "--out", tested.string()}).code, 0);
    const std::string command = std::string("'") + FLIGHTSIM_PROGRAM + "' run '" + file + "' --out '" +
                                shipped.string() + "' > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const std::string a = contents(tested), b = contents(shipped);
    EXPECT_GT(lines(a).size(), 40u);  // a trajectory, not an empty file: 41 samples or more
    EXPECT_TRUE(a == b) << "the shipped program's " << name << " differs from the library's";
    std::filesystem::remove(tested);
    std::filesystem::remove(shipped);
  }
}

TEST(Cli, DemoRunsAndPrintsASummary) {
  const Result r = cli({"demo"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("scenario   Demo"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("final      lat"), std::string::npos) << r.out;
}

}  // namespace
