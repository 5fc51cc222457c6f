#include "fdm/record/writer.h"

namespace fdm::record {

RecordingWriter::RecordingWriter(Sink& sink, const RecordingHeader& header) : sink_(sink) { put(encode_header(header)); }

bool RecordingWriter::put(std::span<const std::uint8_t> bytes) {
  if (ok_ && !sink_.write(bytes)) ok_ = false;
  if (ok_) written_ += bytes.size();
  return ok_;
}

bool RecordingWriter::seal() {
  if (!ok_) return false;
  if (chunk_.empty()) return true;
  buffer_.clear();
  chunk_.finish_into(buffer_);
  return put(buffer_);  // one write per chunk: a kill leaves whole chunks and at most one torn one
}

}  // namespace fdm::record
