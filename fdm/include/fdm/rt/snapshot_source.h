#pragma once
// Where renderer and instruments read snapshots from: the live FDM thread (Runtime) or a replay
// (fdm::record::Player). Both publish through a Seqlock, so reading never blocks the writer and
// a reader cannot tell a replay from a live flight.
#include <cstdint>

#include "fdm/rt/snapshot.h"

namespace fdm::rt {

class SnapshotSource {
 public:
  virtual ~SnapshotSource() = default;
  /// From any thread, at any rate: the latest snapshot, never torn.
  virtual Snapshot snapshot() const = 0;
  /// Number of snapshots published so far (a reader can tell whether anything is new).
  virtual std::uint64_t snapshot_version() const = 0;
};

}  // namespace fdm::rt
