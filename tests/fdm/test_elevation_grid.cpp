// A user's elevation model under the default airfield (fdm/elevation_grid.h): the grid's bilinear
// sampling, the .r16 reader, the scenario's <terrain><elevation> element and its errors.
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "fdm/elevation_grid.h"
#include "fdm/file_error.h"
#include "fdm/scenario.h"

namespace {

namespace fs = std::filesystem;

// A folder of its own for each test, for its scenario and elevation files.
fs::path scratch_dir() {
  const testing::TestInfo* t = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() / ("flightsim_elevation_" + std::string(t->name()));
  fs::create_directories(d);
  return d;
}

// Samples of a ridge-and-valley pattern, north row first (the file's order).
std::vector<std::uint16_t> ridge_samples(int side) {
  std::vector<std::uint16_t> v(static_cast<std::size_t>(side) * side);
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c)
      v[static_cast<std::size_t>(r) * side + c] =
          static_cast<std::uint16_t>(30000.0 + 25000.0 * std::sin(0.11 * c) * std::cos(0.07 * r));
  return v;
}

void write_r16(const fs::path& file, const std::vector<std::uint16_t>& samples) {
  std::ofstream out(file, std::ios::binary);
  for (std::uint16_t s : samples) out.put(static_cast<char>(s & 0xff)).put(static_cast<char>(s >> 8));
}

// n zero bytes (a sparse file: a 128 MiB one costs nothing).
void write_bytes(const fs::path& file, std::size_t n) {
  std::ofstream(file, std::ios::binary | std::ios::trunc).close();
  fs::resize_file(file, n);
}

std::string scenario_xml(const std::string& elevation_attributes, const std::string& start) {
  return R"(<scenario name="on a user's terrain">
  <vehicle file=")" + std::string(FLIGHTSIM_DATA_DIR) + R"(/aircraft/c172/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <environment><terrain model="default_airfield"><elevation )" + elevation_attributes + R"(/></terrain></environment>
  )" + start + R"(
  <run><duration unit="s">0</duration><step unit="s">0.01</step><output_interval unit="s">1</output_interval></run>
</scenario>)";
}

const std::string kInFlight = R"(<initial_state><latitude unit="deg">47</latitude><longitude unit="deg">8</longitude>
  <altitude unit="m">3000</altitude><velocity_ned unit="m/s">50 0 0</velocity_ned>
  <attitude><roll>0</roll><pitch>0</pitch><heading>0</heading></attitude>
  <body_rates>0 0 0</body_rates></initial_state>)";

fdm::Scenario load(const fs::path& dir, const std::string& attributes, const std::string& start = kInFlight,
                   const fdm::ScenarioOptions& options = {}) {
  const fs::path file = dir / "scenario.xml";
  std::ofstream(file) << scenario_xml(attributes, start);
  return fdm::load_scenario(file, options);
}

// The message of the FileError that loading throws ("" when none is thrown).
std::string load_error(const fs::path& dir, const std::string& attributes, const fdm::ScenarioOptions& options = {}) {
  try {
    load(dir, attributes, kInFlight, options);
  } catch (const fdm::FileError& e) {
    return e.what();
  }
  return "";
}

// A bilinear function h = a + b e + c n + d e n is reproduced exactly by bilinear interpolation
// between its nodes; outside the grid the edge holds. Tolerance: rounding of ~1e3 m values.
TEST(ElevationGrid, BilinearSamplingReproducesABilinearFunctionAndHoldsTheEdge) {
  const auto h = [](double e, double n) { return 500.0 + 0.01 * e - 0.02 * n + 2e-6 * e * n; };
  const int side = 9;
  const double size = 8000.0;
  std::vector<double> heights;
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) heights.push_back(h(-4000.0 + c * 1000.0, -4000.0 + r * 1000.0));
  const fdm::ElevationGrid g(side, size, heights);
  EXPECT_DOUBLE_EQ(g.spacing_m(), 1000.0);
  EXPECT_EQ(g.node_en(8, 0), Eigen::Vector2d(4000.0, -4000.0));
  for (int k = 0; k < 200; ++k) {
    const double e = -4000.0 + std::fmod(k * 0.6180339887498949, 1.0) * 8000.0, n = -4000.0 + (k + 0.5) * 40.0;
    EXPECT_NEAR(g.height_at({e, n}), h(e, n), 1e-9) << e << " " << n;
  }
  EXPECT_NEAR(g.height_at({9000.0, -7000.0}), h(4000.0, -4000.0), 1e-9);
  EXPECT_NEAR(g.height_at({-1e9, 2500.0}), h(-4000.0, 2500.0), 1e-9);
  EXPECT_NEAR(g.height_at({NAN, NAN}), h(-4000.0, -4000.0), 1e-9);
}

TEST(ElevationGrid, R16FilesAreReadNorthRowFirstAndMappedFromMinToMax) {
  const fs::path f = scratch_dir() / "tiny.r16";
  write_r16(f, {0, 65535, 1, 2, 3, 4, 5, 6, 7});  // north row: 0 65535 1
  const fdm::ElevationImage img = fdm::read_r16(f);
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 3);
  EXPECT_EQ(img.samples, (std::vector<std::uint16_t>{5, 6, 7, 2, 3, 4, 0, 65535, 1}));
  const fdm::ElevationGrid g = fdm::ElevationGrid::from_image(img, 2000.0, 300.0, 1800.0);
  EXPECT_DOUBLE_EQ(g.node_height_m(0, 2), 300.0);   // north-west corner, sample 0
  EXPECT_DOUBLE_EQ(g.node_height_m(1, 2), 1800.0);  // sample 65535
  EXPECT_DOUBLE_EQ(g.height_at({1000.0, -1000.0}), 300.0 + 7.0 / 65535.0 * 1500.0);  // south-east
}

// The scenario's terrain is the file's grid: exactly at the grid's nodes away from the airfield
// (its flattening reaches 900 m past the paved areas), and within each of the terrain's 100 m
// triangles at most a quarter of the cell's twist from the bilinear grid between nodes (a
// triangle and the bilinear patch over the same four nodes differ by v (1 - u) (hA - hB + hC - hD)).
TEST(ElevationGrid, AScenariosUserTerrainIsTheFilesGrid) {
  const fs::path dir = scratch_dir();
  write_r16(dir / "ridge.r16", ridge_samples(321));  // 100 m spacing over 32 km: the terrain's nodes
  const fdm::Scenario sc = load(dir, R"(file="ridge.r16" size="32 km" min="300 m" max="1800 m")");
  ASSERT_TRUE(sc.heightfield);
  const fdm::HeightfieldTerrain& t = *sc.heightfield;
  ASSERT_TRUE(t.parameters().elevation);
  const fdm::ElevationGrid& g = *t.parameters().elevation;
  EXPECT_DOUBLE_EQ(t.parameters().airfield.reference.height_m, g.height_at(Eigen::Vector2d::Zero()));
  EXPECT_DOUBLE_EQ(t.at(t.parameters().airfield.reference).elevation_m, g.height_at(Eigen::Vector2d::Zero()));
  const std::vector<std::uint16_t> file = ridge_samples(321);
  int nodes = 0;
  for (int j = 0; j < t.nodes_per_side(); j += 7)
    for (int i = 0; i < t.nodes_per_side(); i += 5) {
      const Eigen::Vector2d en = t.node_en(i, j);
      if (en.cwiseAbs().maxCoeff() < 2000.0) continue;  // the levelled airfield
      const double v = file[static_cast<std::size_t>(320 - j) * 321 + i];
      EXPECT_DOUBLE_EQ(t.node_height(i, j), 300.0 + v / 65535.0 * 1500.0);
      EXPECT_NE(t.node_cover(i, j), fdm::LandCover::Water);
      ++nodes;
    }
  EXPECT_GT(nodes, 2000);
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d en(-15900.0 + std::fmod(k * 0.6180339887498949, 1.0) * 31800.0, -15900.0 + k * 79.5);
    if (en.cwiseAbs().maxCoeff() < 2000.0) continue;
    const int c = static_cast<int>((en.x() + 16000.0) / 100.0), r = static_cast<int>((en.y() + 16000.0) / 100.0);
    const double twist = g.node_height_m(c, r) - g.node_height_m(c + 1, r) + g.node_height_m(c + 1, r + 1) -
                         g.node_height_m(c, r + 1);
    const double felt = t.at(t.geodetic_from_local(en, 0.0)).elevation_m;
    EXPECT_LE(std::abs(felt - g.height_at(en)), 0.25 * std::abs(twist) + 1e-9) << en.transpose();
  }
}

// On the runway of a user's terrain, the aircraft stands at the file's height at the field.
TEST(ElevationGrid, AGroundStartStandsOnTheUserTerrainsRunway) {
  const fs::path dir = scratch_dir();
  write_r16(dir / "ridge.r16", ridge_samples(65));
  const fdm::Scenario sc = load(dir, R"(file="ridge.r16" size="40 km" min="1000 ft" max="6000 ft")",
                                R"(<ground_start><runway end="09"/></ground_start>)");
  const double field_m = sc.heightfield->parameters().airfield.reference.height_m;
  EXPECT_GT(field_m, 1000.0 * 0.3048);
  EXPECT_DOUBLE_EQ(sc.terrain->at(sc.initial.position).elevation_m, field_m);
  // The C172's reference point stands ~1 to 2 m above the ground on its gear.
  EXPECT_GT(sc.initial.position.height_m - field_m, 0.3);
  EXPECT_LT(sc.initial.position.height_m - field_m, 3.0);
}

// Other formats go through the program's decoder; without one, the error says so.
TEST(ElevationGrid, OtherFormatsGoThroughTheProgramsDecoder) {
  const fs::path dir = scratch_dir();
  write_bytes(dir / "hills.png", 10);
  const std::string attributes = R"(file="hills.png" size="32 km" min="0 m" max="100 m")";
  const std::string e = load_error(dir, attributes);
  EXPECT_NE(e.find("hills.png"), std::string::npos) << e;
  EXPECT_NE(e.find("built without image support"), std::string::npos) << e;
  fdm::ScenarioOptions o;
  fs::path asked;
  o.decode_elevation_image = [&](const fs::path& f) {
    asked = f;
    return fdm::ElevationImage{2, 2, {0, 65535, 65535, 0}};
  };
  const fdm::Scenario sc = load(dir, attributes, kInFlight, o);
  EXPECT_EQ(asked, dir / "hills.png");
  EXPECT_DOUBLE_EQ(sc.heightfield->parameters().elevation->node_height_m(1, 0), 100.0);
  o.decode_elevation_image = [](const fs::path&) { return fdm::ElevationImage{3, 2, std::vector<std::uint16_t>(6)}; };
  EXPECT_NE(load_error(dir, attributes, o).find("square elevation image"), std::string::npos);
}

struct BadElevation {
  const char* attributes;
  std::size_t file_bytes;  // of elevation.r16
  const char* expected;    // in the message
};

TEST(ElevationGrid, BadFilesAndValuesAreClearErrors) {
  const fs::path dir = scratch_dir();
  const BadElevation cases[] = {
      {R"(file="none.r16" size="32 km" min="0 m" max="9 m")", 8, "none.r16"},
      {R"(file="elevation.r16" size="32 km" min="0 m" max="9 m")", 2 * 9 + 2, "not one"},       // 3x3 + a sample
      {R"(file="elevation.r16" size="32 km" min="0 m" max="9 m")", 2 * 16 - 1, "31 bytes"},     // truncated 4x4
      {R"(file="elevation.r16" size="32 km" min="0 m" max="9 m")", 2 * 3 * 4, "square grid"},   // 3 x 4
      {R"(file="elevation.r16" size="32 km" min="0 m" max="9 m")", 2, "at least 2 x 2"},
      {R"(file="elevation.r16" size="32 km" min="0 m" max="9 m")", 2 * 8194 * 8194, "at most 8193 x 8193"},
      {R"(file="elevation.r16" size="32 km" min="90 m" max="9 m")", 8, "min at or below max"},
      {R"(file="elevation.r16" size="32" min="0 m" max="9 m")", 8, "size=\"NUMBER UNIT\""},
      {R"(file="elevation.r16" size="32 km" min="0 kg" max="9 m")", 8, "min=\"NUMBER UNIT\""},
      {R"(file="elevation.r16" size="32 km" min="0 m" max="nine m")", 8, "max=\"NUMBER UNIT\""},
      {R"(file="elevation.r16" size="0.1 km" min="0 m" max="9 m")", 8, "from 1 km"},
      {R"(size="32 km" min="0 m" max="9 m")", 8, "file"},
  };
  for (const BadElevation& c : cases) {
    write_bytes(dir / "elevation.r16", c.file_bytes);
    const std::string e = load_error(dir, c.attributes);
    EXPECT_NE(e.find("scenario.xml"), std::string::npos) << e;
    EXPECT_NE(e.find("elevation"), std::string::npos) << e;
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.attributes << " " << c.file_bytes << ": " << e;
  }
}

}  // namespace
