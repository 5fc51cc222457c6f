#pragma once
// Writes a recording to a sink: the header at once, then one chunk per seal(). Single-threaded
// (the Recorder's thread, or an offline run).
#include <cstdint>
#include <string>
#include <vector>

#include "fdm/record/format.h"
#include "fdm/record/sink.h"

namespace fdm::record {

class RecordingWriter {
 public:
  /// Writes the header; check ok() (an unwritable sink fails here).
  RecordingWriter(Sink& sink, const RecordingHeader& header);

  /// Nothing more is kept once a write has failed.
  void add(const rt::StreamRecord& r) {
    if (ok_) chunk_.add(r);
  }
  void add(const EndRecord& e) {
    if (ok_) chunk_.add(e);
  }
  /// Writes the chunk built so far (nothing if it is empty). False on a write error.
  bool seal();

  bool ok() const { return ok_; }
  std::string error() const { return sink_.error(); }
  std::size_t pending_bytes() const { return chunk_.payload_bytes(); }
  std::uint64_t bytes_written() const { return written_; }

 private:
  bool put(std::span<const std::uint8_t> bytes);
  Sink& sink_;
  ChunkEncoder chunk_;
  std::vector<std::uint8_t> buffer_;
  bool ok_ = true;
  std::uint64_t written_ = 0;
};

}  // namespace fdm::record
