// The recording format and its reader: CRC-32, round trips, truncation at every byte,
// corruption in every chunk, and files that are not recordings.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "fdm/file_error.h"
#include "fdm/record/crc32.h"
#include "fixtures.h"

namespace {

using fdm::record::parse_recording;
using fdm::record::Recording;
using flightsim::test::encode;
using flightsim::test::synthetic_stream;

std::span<const std::uint8_t> bytes_of(std::string_view s) { return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}; }

std::vector<fdm::rt::StepRecord> steps_of(const std::vector<fdm::rt::StreamRecord>& records) {
  std::vector<fdm::rt::StepRecord> out;
  for (const auto& r : records)
    if (const auto* s = std::get_if<fdm::rt::StepRecord>(&r)) out.push_back(*s);
  return out;
}

TEST(Crc32, MatchesTheCheckValueOfTheStandardAndContinuesAcrossCalls) {
  // The "check" value of CRC-32/ISO-HDLC in the catalogue of parametrised CRC algorithms.
  EXPECT_EQ(fdm::record::crc32(bytes_of("123456789")), 0xCBF43926u);
  EXPECT_EQ(fdm::record::crc32(bytes_of("")), 0u);
  EXPECT_EQ(fdm::record::crc32(bytes_of("56789"), fdm::record::crc32(bytes_of("1234"))), 0xCBF43926u);
}

TEST(RecordingFormat, HeaderRoundTripsEveryField) {
  const auto h = flightsim::test::sample_header();
  const Recording r = parse_recording(encode({}, 1), "h.flrec");
  const auto& g = r.header;
  EXPECT_EQ(g.aircraft, h.aircraft);
  EXPECT_EQ(g.vehicle_file, h.vehicle_file);
  EXPECT_EQ(g.vehicle_crc32, h.vehicle_crc32);
  EXPECT_EQ(g.vehicle_bytes, h.vehicle_bytes);
  EXPECT_EQ(g.scenario, h.scenario);
  EXPECT_EQ(g.scenario_file, h.scenario_file);
  EXPECT_EQ(g.earth, h.earth);
  EXPECT_EQ(g.isa_offset_K, h.isa_offset_K);
  ASSERT_EQ(g.wind.size(), 2u);
  EXPECT_EQ(g.wind[1].altitude_m, 1000.0);
  EXPECT_EQ(g.wind[1].wind_ned_mps, h.wind[1].wind_ned_mps);
  EXPECT_EQ(g.initial.latitude_rad, h.initial.latitude_rad);
  EXPECT_TRUE(g.initial.has_airspeed);
  EXPECT_EQ(g.initial.airspeed_mps, 50.0);
  EXPECT_EQ(g.step_s, h.step_s);
  EXPECT_EQ(g.frame_s, h.frame_s);
  EXPECT_EQ(g.output_interval_s, h.output_interval_s);
  EXPECT_EQ(g.start_unix_ns, h.start_unix_ns);
  EXPECT_TRUE(r.end.has_value());
  EXPECT_TRUE(r.warnings.empty());
}

// Whatever the chunking, every record reads back bit for bit, in order.
TEST(RecordingFormat, StreamRoundTripsBitForBitWhateverTheChunking) {
  const auto records = synthetic_stream(100);
  const auto steps = steps_of(records);
  for (std::size_t per_chunk : {1u, 7u, 1000u}) {
    const Recording r = parse_recording(encode(records, per_chunk), "rt.flrec");
    ASSERT_EQ(r.frames.size(), steps.size()) << per_chunk;
    for (std::size_t i = 0; i < steps.size(); ++i)
      ASSERT_TRUE(flightsim::test::frame_equals(r, r.frames[i], steps[i])) << "frame " << i << ", chunks of " << per_chunk;
    ASSERT_EQ(r.commands.size(), 2u);
    EXPECT_EQ(r.commands[0].kind, fdm::rt::Command::Kind::SetFreezes);
    EXPECT_TRUE(r.commands[0].freezes.attitude);
    EXPECT_EQ(r.commands[1].kind, fdm::rt::Command::Kind::Reposition);
    EXPECT_EQ(r.commands[1].serial, 50u);
    EXPECT_EQ(r.commands[1].initial.height_m, 1500.0);
    EXPECT_STREQ(r.commands[1].vehicle_name.data(), "unused");
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_EQ(r.events[0].event.kind, fdm::rt::EventKind::OverG);
    EXPECT_EQ(r.events[0].event.value, 4.5);
    ASSERT_EQ(r.faults.size(), 1u);
    EXPECT_STREQ(r.faults[0].fault.variable.data(), "vel_body_mps.x");
    EXPECT_EQ(r.faults[0].fault.inputs.throttle, 0.9);
    ASSERT_TRUE(r.end.has_value());
    EXPECT_EQ(r.end->serial, 100u);
    EXPECT_EQ(r.chunks, (records.size() + per_chunk - 1) / per_chunk);  // the end record goes into the last
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_TRUE(r.contiguous());
    EXPECT_DOUBLE_EQ(r.duration_s(), 1.0);
  }
}

// The goal: under 200 bytes per recorded frame (here 13 state doubles, 2 component
// states and the delta-coded controls: about 130).
TEST(RecordingFormat, UnderTwoHundredBytesPerFrame) {
  const auto records = synthetic_stream(1000);
  const std::size_t header = encode({}, 1, nullptr, false).size();
  const double per_frame = static_cast<double>(encode(records, 100).size() - header) / 1001.0;
  EXPECT_LT(per_frame, 200.0);
  EXPECT_GT(per_frame, 13 * 8);  // cannot be below the raw state: the test measures something
}

// A file cut at any byte plays up to its last whole chunk, with a warning unless the cut is at
// a chunk boundary.
TEST(RecordingReader, TruncatedAtEveryByteReadsTheWholeChunksBeforeTheCut) {
  const auto records = synthetic_stream(30);
  std::vector<std::size_t> starts;
  const auto bytes = encode(records, 5, &starts);
  starts.push_back(bytes.size());
  const Recording full = parse_recording(bytes, "t.flrec");
  for (std::size_t cut = starts.front(); cut < bytes.size(); ++cut) {
    const Recording r = parse_recording(std::span(bytes).first(cut), "t.flrec");
    std::size_t whole = 0;
    while (starts[whole + 1] <= cut) ++whole;  // chunks that end at or before the cut
    const bool boundary = starts[whole] == cut;
    EXPECT_EQ(r.chunks, whole) << cut;
    EXPECT_EQ(r.truncated, !boundary) << cut;
    ASSERT_EQ(r.warnings.size(), 1u) << cut;
    const char* expected = boundary ? "t.flrec: no end record" : "t.flrec: offset ";
    EXPECT_EQ(r.warnings.front().rfind(expected, 0), 0u) << r.warnings.front();
    ASSERT_LE(r.frames.size(), full.frames.size());
    for (std::size_t i = 0; i < r.frames.size(); ++i) EXPECT_EQ(r.frames[i].serial, full.frames[i].serial);
  }
  // Inside the header it is an error, not a warning.
  EXPECT_THROW(parse_recording(std::span(bytes).first(starts.front() - 1), "t.flrec"), fdm::FileError);
}

// One damaged byte anywhere in a chunk (its header or its payload) loses that chunk only, and
// the warning names the chunk's offset. (A damaged length in the last chunk reads as a file
// cut short: without a later chunk the two cannot be told apart.)
TEST(RecordingReader, ABadCrcSkipsThatChunkOnlyAndSaysWhere) {
  const auto records = synthetic_stream(30);
  std::vector<std::size_t> starts;
  const auto bytes = encode(records, 5, &starts);
  const Recording full = parse_recording(bytes, "c.flrec");
  for (std::size_t c = 0; c < starts.size(); ++c) {
    const std::size_t end = c + 1 < starts.size() ? starts[c + 1] : bytes.size();
    for (std::size_t at : {starts[c] + 1, starts[c] + 5, starts[c] + 20, (starts[c] + end) / 2, end - 1}) {
      auto damaged = bytes;
      damaged[at] ^= 0x40;
      const Recording r = parse_recording(damaged, "c.flrec");
      EXPECT_EQ(r.bad_chunks + r.truncated, 1u) << "chunk " << c << " byte " << at;
      EXPECT_EQ(r.chunks, full.chunks - 1) << "chunk " << c << " byte " << at;
      ASSERT_FALSE(r.warnings.empty());
      EXPECT_NE(r.warnings.front().find("offset " + std::to_string(starts[c]) + ":"), std::string::npos)
          << r.warnings.front();
    }
  }
}

void expect_file_error(std::span<const std::uint8_t> bytes, const std::string& expected_text) {
  try {
    parse_recording(bytes, "bad.flrec");
    ADD_FAILURE() << "accepted; expected: " << expected_text;
  } catch (const fdm::FileError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("bad.flrec: ", 0), 0u) << m;
    EXPECT_NE(m.find(expected_text), std::string::npos) << m;
  }
}

TEST(RecordingReader, AFileThatIsNotARecordingIsAClearError) {
  expect_file_error(bytes_of("<?xml version=\"1.0\"?><scenario/>"), "expected a flightsim recording");
  expect_file_error(bytes_of(""), "found 0 bytes");
  auto bytes = encode(synthetic_stream(3), 2);
  auto v2 = bytes;
  v2[8] = 4;  // version field: one this reader does not know
  expect_file_error(v2, "expected recording format version 1 to 3, found version 4");
  auto header = bytes;
  header[20] ^= 1;  // inside the header payload
  expect_file_error(header, "header CRC-32");
  auto length = bytes;
  length[14] = 0x7F;  // a header length of about 2 GB
  expect_file_error(length, "a header of");
}

TEST(RecordingReader, AMissingFileIsAClearError) {
  try {
    fdm::record::read_recording("/nonexistent/flight.flrec");
    FAIL();
  } catch (const fdm::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/flight.flrec: expected a readable recording"), std::string::npos)
        << e.what();
  }
}

}  // namespace
