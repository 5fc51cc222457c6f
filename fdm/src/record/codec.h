#pragma once
// Encoding and decoding of the format's compound fields, one pair per type, side by side so
// that the two can be read against each other (and against docs/recording.md).
#include <cstdint>

#include "fdm/record/bytes.h"
#include "fdm/record/format.h"

namespace fdm::record::codec {

/// Controls as a 13-bit mask of the fields that differ from `base`, then those fields.
void put_controls(ByteWriter& w, const Controls& c, const Controls& base);
Controls get_controls(ByteReader& r, const Controls& base);

/// The state: position, attitude (w, x, y, z), velocity, body rate, then a count and the
/// component states.
void put_state(ByteWriter& w, const rt::PlainState& s);
void get_state(ByteReader& r, rt::PlainState& s);

void put_initial(ByteWriter& w, const rt::PlainInitialConditions& ic);
rt::PlainInitialConditions get_initial(ByteReader& r);

void put_header(ByteWriter& w, const RecordingHeader& h);
RecordingHeader get_header(ByteReader& r);

void put_command(ByteWriter& w, const rt::CommandRecord& c);
rt::CommandRecord get_command(ByteReader& r);
void put_event(ByteWriter& w, const rt::EventRecord& e);
rt::EventRecord get_event(ByteReader& r);
void put_fault(ByteWriter& w, const rt::FaultRecord& f);
/// The complete moment (format version 2).
void put_moment(ByteWriter& w, const rt::MomentRecord& m);
rt::MomentRecord get_moment(ByteReader& r);
rt::FaultRecord get_fault(ByteReader& r);

/// Flags of a step record: which of the delta-coded fields are present.
inline constexpr std::uint8_t kSerialPresent = 1, kStepPresent = 2, kControlsPresent = 4;

}  // namespace fdm::record::codec
