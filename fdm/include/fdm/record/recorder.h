#pragma once
// The recorder: a thread of its own that drains the runtime's per-step stream (never blocking
// the FDM thread: it only pops from a lock-free ring) and writes every record to a sink, one
// chunk at least every `flush_interval_s` of wall time, so a process killed with SIGKILL loses
// at most that much. A write error (disk full, unwritable path) stops the recorder with one
// clear message; the flight goes on (the runtime then counts the records nobody takes).
// The file starts with the complete moment of the simulation (fdm/rt/moment.h), so a recording
// started in mid-flight re-simulates bit for bit like one started with the flight.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <thread>

#include "fdm/record/format.h"
#include "fdm/record/sink.h"
#include "fdm/record/writer.h"
#include "fdm/rt/runtime.h"

namespace fdm::record {

struct RecorderOptions {
  double flush_interval_s = 0.5;       // a chunk at least this often (the SIGKILL loss bound)
  double poll_interval_s = 0.05;       // how often the stream is drained
  std::size_t max_chunk_bytes = 256 * 1024;
  /// The one message when recording stops on an error. Default: stderr.
  std::function<void(std::string_view)> log;
};

class Recorder {
 public:
  enum class Status : std::uint8_t { Idle, Recording, Stopped, Failed };

  /// `runtime` must have a record stream (RuntimeConfig::record_capacity > 0) and outlive the
  /// recorder; this recorder must be its only reader of the stream.
  Recorder(rt::Runtime& runtime, const RecordingHeader& header, std::unique_ptr<Sink> sink, RecorderOptions options = {});
  ~Recorder();  // stop()
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Writes the header and starts the thread (no thread if the header cannot be written).
  void start();
  /// Drains what the runtime has handed over, writes the end record, closes. Call it after the
  /// runtime has stopped to get every step.
  void stop();

  Status status() const { return status_.load(std::memory_order_acquire); }
  /// Why it failed (valid once status() is Failed).
  std::string error() const;
  std::uint64_t records_written() const { return records_.load(std::memory_order_relaxed); }
  std::uint64_t bytes_written() const { return bytes_.load(std::memory_order_relaxed); }

 private:
  void run();
  bool drain();  // false on a write error
  bool take(const rt::StreamRecord& r);  // false: before the first moment, not written
  void fail();

  rt::Runtime& runtime_;
  RecordingHeader header_;
  std::unique_ptr<Sink> sink_;
  RecorderOptions options_;
  std::unique_ptr<RecordingWriter> writer_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<Status> status_{Status::Idle};
  std::atomic<std::uint64_t> records_{0}, bytes_{0};
  std::uint64_t last_serial_ = 0;  // of the last record written (recorder thread)
  bool started_ = false;           // the first moment has been written (recorder thread)
  std::uint64_t join_step_ = 0;    // a flight joined under way: its step then; older moments are not ours
  std::string error_;  // written before status_ becomes Failed (release), read after (acquire)
};

}  // namespace fdm::record
