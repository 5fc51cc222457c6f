#pragma once
// Exports of a recording for other tools: Tacview ACMI 2.1 (text) and KML (a gx:Track for Google
// Earth with the attitude as a model track). Both write the frames `select_frames` picks, with
// the air data and angles of fdm::sample, walking a streamed recording chunk by chunk.
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "fdm/record/recording.h"
#include "fdm/simulation.h"
#include "fdm/trajectory.h"

namespace fdm::record {

/// Called with the fraction done (0 to 1) now and then, for long exports.
using Progress = std::function<void(double)>;

/// The frames at every `interval_s` of simulated time (those whose step count is a multiple of
/// interval / step, as `flightsim run` writes its CSV); interval 0: every frame.
std::vector<std::size_t> select_frames(const Recording& rec, double interval_s);
/// The same frames without the list (a streamed recording's memory does not grow with its
/// length): `each(frame, fraction walked)` in order. Returns how many.
std::size_t for_each_selected(const Recording& rec, double interval_s, const std::function<void(const Frame&, double)>& each);

/// The output sample of a frame (fdm::sample of its state), using `scratch`: a simulation of
/// the recording's vehicle and environment (session.h).
TrajectoryPoint sample_frame(const Recording& rec, const Frame& f, Simulation& scratch);

/// Time of a frame as ISO 8601 UTC with milliseconds, from the recording's start time.
std::string utc_time(const Recording& rec, double timeline_s);

struct ExportOptions {
  double interval_s = 0.0;             // see select_frames
  std::string model_href = "model.dae";  // KML: the COLLADA model the track moves
  Progress progress;
};

/// Both return the number of frames written.
std::size_t export_acmi(const Recording& rec, Simulation scratch, std::ostream& out, const ExportOptions& opt = {});
std::size_t export_kml(const Recording& rec, Simulation scratch, std::ostream& out, const ExportOptions& opt = {});

}  // namespace fdm::record
