// The streamed reader (open_recording, index_recording): the same frames, records and warnings
// as the reader in memory, whatever the chunking, the damage or the cut; a bounded cache; the
// player on it; and a file changed under it.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "fdm/file_error.h"
#include "fdm/record/frame_store.h"
#include "fdm/record/player.h"
#include "fdm/record/session.h"
#include "fixtures.h"
#include "flight.h"

namespace {

using fdm::record::FrameStore;
using fdm::record::Recording;
using flightsim::test::encode;
using flightsim::test::synthetic_stream;

bool same_frame(const fdm::record::Frame& a, const fdm::record::Frame& b) {
  return a.serial == b.serial && a.step == b.step && flightsim::test::same_controls(a.inputs, b.inputs) &&
         flightsim::test::same_state(Recording::state(a), Recording::state(b));
}

// Everything a reader reports, the streamed one against the one in memory.
void expect_same(const Recording& streamed, const Recording& in_memory, const std::string& where) {
  ASSERT_EQ(streamed.frame_count(), in_memory.frames.size()) << where;
  EXPECT_TRUE(streamed.frames.empty()) << where;  // nothing decoded up front
  for (std::size_t i = 0; i < in_memory.frames.size(); ++i)
    ASSERT_TRUE(same_frame(streamed.frame(i), in_memory.frames[i])) << where << ", frame " << i;
  EXPECT_EQ(streamed.warnings, in_memory.warnings) << where;
  EXPECT_EQ(streamed.chunks, in_memory.chunks) << where;
  EXPECT_EQ(streamed.bad_chunks, in_memory.bad_chunks) << where;
  EXPECT_EQ(streamed.truncated, in_memory.truncated) << where;
  EXPECT_EQ(streamed.log.size(), in_memory.log.size()) << where;
  EXPECT_EQ(streamed.events.size(), in_memory.events.size()) << where;
  EXPECT_EQ(streamed.commands.size(), in_memory.commands.size()) << where;
  EXPECT_EQ(streamed.end.has_value(), in_memory.end.has_value()) << where;
  EXPECT_EQ(streamed.duration_s(), in_memory.duration_s()) << where;
  EXPECT_EQ(streamed.contiguous(), in_memory.contiguous()) << where;
}

TEST(StreamedReader, ReadsWhatTheReaderInMemoryReadsWhateverTheChunking) {
  const auto records = synthetic_stream(100);
  for (std::size_t per_chunk : {1u, 7u, 1000u}) {
    const auto bytes = encode(records, per_chunk);
    expect_same(fdm::record::index_recording(bytes, "s.flrec"), fdm::record::parse_recording(bytes, "s.flrec"),
                "chunks of " + std::to_string(per_chunk));
  }
}

TEST(StreamedReader, CutAtEveryByteOrDamagedInEveryChunkReportsAsTheReaderInMemory) {
  const auto records = synthetic_stream(30);
  std::vector<std::size_t> starts;
  const auto bytes = encode(records, 5, &starts);
  for (std::size_t cut = starts.front(); cut < bytes.size(); ++cut) {
    const auto part = std::span(bytes).first(cut);
    expect_same(fdm::record::index_recording(part, "t.flrec"), fdm::record::parse_recording(part, "t.flrec"),
                "cut at " + std::to_string(cut));
  }
  for (std::size_t at = starts.front(); at < bytes.size(); at += 3) {
    auto damaged = bytes;
    damaged[at] ^= 0x40;
    expect_same(fdm::record::index_recording(damaged, "c.flrec"), fdm::record::parse_recording(damaged, "c.flrec"),
                "damaged at " + std::to_string(at));
  }
}

TEST(StreamedReader, TheFrameAtASerialIsTheLastAtOrBeforeIt) {
  const auto bytes = encode(synthetic_stream(100), 7);
  const Recording s = fdm::record::index_recording(bytes, "f.flrec"), m = fdm::record::parse_recording(bytes, "f.flrec");
  for (std::uint64_t serial = 0; serial <= 110; ++serial)
    EXPECT_EQ(s.frame_at_serial(serial), m.frame_at_serial(serial)) << serial;
  EXPECT_EQ(s.frame_at_serial(0), 0u);
  EXPECT_EQ(s.frame_at_serial(1000), s.frame_count() - 1);
}

// The memory bound: however the frames are visited, at most kCachedChunks chunks are held; a
// walk from start to end decodes each chunk once.
TEST(StreamedReader, HoldsAtMostAFewChunksAndDecodesEachOnceOnAWalk) {
  const auto bytes = encode(synthetic_stream(2000), 10);
  const Recording r = fdm::record::index_recording(bytes, "m.flrec");
  ASSERT_TRUE(r.store);
  EXPECT_EQ(r.store->decodes(), 0u);  // the scan keeps no frames
  for (std::size_t i = 0; i < r.frame_count(); ++i) ASSERT_LE((r.frame(i), r.store->cached()), FrameStore::kCachedChunks);
  EXPECT_EQ(r.store->decodes(), r.store->chunk_count());
  std::mt19937 gen(3);
  std::uniform_int_distribution<std::size_t> any(0, r.frame_count() - 1);
  for (int k = 0; k < 500; ++k) ASSERT_LE((r.frame(any(gen)), r.store->cached()), FrameStore::kCachedChunks);
}

// The player cannot tell the streamed recording from the one in memory: the same snapshots, bit
// for bit, anywhere on the timeline (between frames, across the reset, at the ends).
TEST(StreamedReader, ThePlayerGivesTheSameSnapshotsAsInMemory) {
  std::vector<fdm::rt::StreamRecord> records;
  for (std::uint64_t k = 0; k < 300; ++k) {
    fdm::rt::StepRecord s = flightsim::test::synthetic_step(k);
    s.state.att_ecef_wxyz = {1.0, 0.0, 0.0, 0.0};
    s.state.component_count = 0;
    records.emplace_back(s);
  }
  fdm::record::MemorySink sink;
  fdm::record::RecordingWriter w(sink, flightsim::test::header_of_test_flight());
  for (std::size_t i = 0; i < records.size(); ++i) {
    w.add(records[i]);
    if (i % 13 == 12) w.seal();
  }
  w.seal();
  const auto& bytes = sink.bytes();
  auto play = [&](Recording r) {
    auto rec = std::make_shared<const Recording>(std::move(r));
    return fdm::record::Player(rec, fdm::record::simulation_of(rec->header, flightsim::test::spool_vehicle()));
  };
  const auto streamed = play(fdm::record::index_recording(bytes, "p.flrec"));
  const auto in_memory = play(fdm::record::parse_recording(bytes, "p.flrec"));
  ASSERT_EQ(streamed.duration_s(), in_memory.duration_s());
  for (double t = -0.5; t < streamed.duration_s() + 0.5; t += 0.0123) {
    const auto a = streamed.snapshot_at(t), b = in_memory.snapshot_at(t);
    ASSERT_EQ(streamed.frame_at(t), in_memory.frame_at(t)) << t;
    ASSERT_EQ(a.step, b.step) << t;
    ASSERT_TRUE(flightsim::test::same_bits(a.pos_ecef_m, b.pos_ecef_m)) << t;
    ASSERT_TRUE(flightsim::test::same_bits(a.att_ecef_wxyz, b.att_ecef_wxyz)) << t;
    ASSERT_TRUE(flightsim::test::same_bits(a.vel_body_mps, b.vel_body_mps)) << t;
    ASSERT_TRUE(flightsim::test::same_bits(a.time_s, b.time_s)) << t;
  }
}

void write(const std::filesystem::path& p, const std::vector<std::uint8_t>& bytes) {
  std::ofstream o(p, std::ios::binary | std::ios::trunc);
  o.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// A recording rewritten after it was opened (a recorder started again on the same name) is an
// error naming the file and the chunk, never other frames under the old index.
TEST(StreamedReader, AFileChangedAfterOpeningIsAClearError) {
  const auto dir = flightsim::test::temp_dir("streamed");
  const auto file = dir / "changed.flrec";
  auto bytes = encode(synthetic_stream(100), 7);
  write(file, bytes);
  const Recording r = fdm::record::open_recording(file);
  EXPECT_TRUE(same_frame(r.frame(0), fdm::record::parse_recording(bytes, file).frames[0]));
  bytes[bytes.size() * 3 / 4] ^= 0x01;  // a frame's state in a chunk not yet read
  write(file, bytes);
  try {
    for (std::size_t i = 0; i < r.frame_count(); ++i) r.frame(i);
    FAIL() << "read a changed file";
  } catch (const fdm::FileError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(file.string() + ":", 0), 0u) << m;
    EXPECT_NE(m.find("the file changed"), std::string::npos) << m;
  }
  std::filesystem::remove_all(dir);
}

TEST(StreamedReader, AMissingFileIsAClearError) {
  EXPECT_THROW(fdm::record::open_recording("/nonexistent/flight.flrec"), fdm::FileError);
}

}  // namespace
