#include "fdm/record/recorder.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

namespace fdm::record {

Recorder::Recorder(rt::Runtime& runtime, const RecordingHeader& header, std::unique_ptr<Sink> sink, RecorderOptions options)
    : runtime_(runtime), header_(header), sink_(std::move(sink)), options_(std::move(options)) {
  if (runtime_.config().record_capacity == 0)
    throw std::invalid_argument("recorder: the runtime has no record stream (RuntimeConfig::record_capacity is 0)");
  if (!options_.log) options_.log = [](std::string_view line) { std::fprintf(stderr, "%.*s\n", int(line.size()), line.data()); };
}

Recorder::~Recorder() { stop(); }

std::string Recorder::error() const { return status() == Status::Failed ? error_ : std::string(); }

void Recorder::fail() {
  error_ = writer_->error();
  status_.store(Status::Failed, std::memory_order_release);
  options_.log("flightsim: recording stopped: " + error_ + " (the flight goes on)");
}

void Recorder::start() {
  if (status() != Status::Idle) return;
  writer_ = std::make_unique<RecordingWriter>(*sink_, header_);
  if (!writer_->ok()) return fail();
  status_.store(Status::Recording, std::memory_order_release);
  // A flight under way: ask for the moment it is at. A runtime not started yet hands over its
  // starting moment by itself.
  if (runtime_.joinable()) {
    join_step_ = runtime_.snapshot().step;
    runtime_.send(rt::Command::record_moment());
  }
  thread_ = std::thread([this] { run(); });
}

// The file starts at the first complete moment; what came before it is not part of this flight's
// record. The moment's state is also the recording's first frame.
bool Recorder::take(const rt::StreamRecord& r) {
  const auto* m = std::get_if<rt::MomentRecord>(&r);
  // The ring may still hold the moment of the thread's start: the file begins at the one asked for.
  if (!started_ && (!m || m->moment.step < join_step_)) return false;
  writer_->add(r);
  if (!started_) {
    rt::StepRecord first;
    first.serial = m->serial;
    first.step = m->moment.step;
    first.inputs = m->moment.controls;
    first.state = m->moment.state;
    writer_->add(rt::StreamRecord(first));
    started_ = true;
  }
  return true;
}

bool Recorder::drain() {
  while (auto r = runtime_.next_record()) {
    if (!take(*r)) continue;
    std::visit([this](const auto& rec) { last_serial_ = rec.serial; }, *r);
    records_.fetch_add(1, std::memory_order_relaxed);
    if (writer_->pending_bytes() >= options_.max_chunk_bytes && !writer_->seal()) return false;
  }
  return true;
}

void Recorder::run() {
  using Clock = std::chrono::steady_clock;
  const auto poll = std::chrono::duration<double>(options_.poll_interval_s);
  const auto flush = std::chrono::duration<double>(options_.flush_interval_s);
  auto last_seal = Clock::now();
  while (!stop_.load(std::memory_order_acquire)) {
    bool ok = drain();
    if (ok && Clock::now() - last_seal >= flush) {
      ok = writer_->seal();
      last_seal = Clock::now();
    }
    bytes_.store(writer_->bytes_written(), std::memory_order_relaxed);
    if (!ok) return fail();
    std::this_thread::sleep_for(poll);
  }
  bool ok = drain();
  if (ok) {
    writer_->add(EndRecord{last_serial_, runtime_.snapshot().telemetry.record_overruns});
    ok = writer_->seal();
  }
  bytes_.store(writer_->bytes_written(), std::memory_order_relaxed);
  if (!ok) return fail();
  status_.store(Status::Stopped, std::memory_order_release);
}

void Recorder::stop() {
  if (!thread_.joinable()) return;
  stop_.store(true, std::memory_order_release);
  thread_.join();
}

}  // namespace fdm::record
