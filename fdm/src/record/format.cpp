#include "fdm/record/format.h"

#include <type_traits>

#include "codec.h"
#include "fdm/record/crc32.h"

namespace fdm::record {

const char* to_string(rt::EventKind k) {
  switch (k) {
    case rt::EventKind::OverG: return "over-g";
    case rt::EventKind::UnderG: return "under-g";
    case rt::EventKind::Overspeed: return "overspeed";
    case rt::EventKind::GroundImpact: return "ground impact";
    case rt::EventKind::HardLanding: return "hard landing";
    case rt::EventKind::StructureStrike: return "structure strike";
    case rt::EventKind::StrutOverTravel: return "strut over-travel";
  }
  return "event";
}

const char* to_string(rt::Command::Kind k) {
  using K = rt::Command::Kind;
  switch (k) {
    case K::Pause: return "pause";
    case K::Resume: return "resume";
    case K::Reset: return "reset";
    case K::Reposition: return "reposition";
    case K::SetTimeAcceleration: return "time acceleration";
    case K::SetFreezes: return "freezes";
    case K::ChangeVehicle: return "change of vehicle";
    case K::Shutdown: return "shutdown";
    case K::Restore: return "restore";
    case K::RecordMoment: return "moment";
  }
  return "command";
}

std::vector<std::uint8_t> encode_header(const RecordingHeader& h) {
  std::vector<std::uint8_t> payload;
  ByteWriter p(payload);
  codec::put_header(p, h);
  std::vector<std::uint8_t> out(kMagic.begin(), kMagic.end());
  ByteWriter w(out);
  w.u16(kVersion);
  w.u16(0);  // flags, none yet
  w.u32(static_cast<std::uint32_t>(payload.size()));
  out.insert(out.end(), payload.begin(), payload.end());
  w.u32(crc32(out));
  return out;
}

void ChunkEncoder::note_serial(std::uint64_t serial) {
  if (count_++ == 0) first_serial_ = serial;
}

void ChunkEncoder::add(const rt::StreamRecord& r) {
  ByteWriter w(payload_);
  std::visit(
      [&](const auto& rec) {
        using T = std::decay_t<decltype(rec)>;
        note_serial(rec.serial);
        if constexpr (std::is_same_v<T, rt::StepRecord>) {
          step(rec);
        } else if constexpr (std::is_same_v<T, rt::CommandRecord>) {
          w.u8(static_cast<std::uint8_t>(RecordType::Command));
          codec::put_command(w, rec);
        } else if constexpr (std::is_same_v<T, rt::MomentRecord>) {
          w.u8(static_cast<std::uint8_t>(RecordType::Moment));
          codec::put_moment(w, rec);
        } else if constexpr (std::is_same_v<T, rt::EventRecord>) {
          w.u8(static_cast<std::uint8_t>(RecordType::Event));
          codec::put_event(w, rec);
        } else {
          w.u8(static_cast<std::uint8_t>(RecordType::Fault));
          codec::put_fault(w, rec);
        }
      },
      r);
}

void ChunkEncoder::add(const EndRecord& e) {
  note_serial(e.serial);
  ByteWriter w(payload_);
  w.u8(static_cast<std::uint8_t>(RecordType::End));
  w.u64(e.serial);
  w.u64(e.lost_records);
}

void ChunkEncoder::step(const rt::StepRecord& s) {
  ByteWriter w(payload_);
  std::uint8_t flags = 0;
  if (!have_step_ || s.serial != serial_ + 1) flags |= codec::kSerialPresent;
  if (!have_step_ || s.step != step_ + 1) flags |= codec::kStepPresent;
  const Controls base = have_step_ ? controls_ : Controls{};
  std::vector<std::uint8_t> controls;
  ByteWriter c(controls);
  codec::put_controls(c, s.inputs, base);
  if (controls.size() > 2) flags |= codec::kControlsPresent;  // more than an empty mask
  w.u8(static_cast<std::uint8_t>(RecordType::Step));
  w.u8(flags);
  if (flags & codec::kSerialPresent) w.u64(s.serial);
  if (flags & codec::kStepPresent) w.u64(s.step);
  if (flags & codec::kControlsPresent) payload_.insert(payload_.end(), controls.begin(), controls.end());
  codec::put_state(w, s.state);
  have_step_ = true;
  serial_ = s.serial;
  step_ = s.step;
  controls_ = s.inputs;
}

void ChunkEncoder::finish_into(std::vector<std::uint8_t>& out) {
  const std::size_t start = out.size();
  ByteWriter w(out);
  w.u32(kChunkTag);
  w.u32(static_cast<std::uint32_t>(payload_.size()));
  w.u64(first_serial_);
  w.u32(count_);
  // The CRC covers the chunk header before it and the payload after it.
  std::uint32_t crc = crc32(std::span(out).subspan(start));
  crc = crc32(payload_, crc);
  w.u32(crc);
  out.insert(out.end(), payload_.begin(), payload_.end());
  payload_.clear();  // keeps its capacity for the next chunk
  count_ = 0;
  have_step_ = false;
}

}  // namespace fdm::record
