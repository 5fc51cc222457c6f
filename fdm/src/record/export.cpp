#include "fdm/record/export.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <ctime>

namespace fdm::record {
namespace {

// Shortest text that reads back as the same double.
std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string escape_xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// ACMI property values end at a comma or a line end; both are escaped with a backslash.
std::string escape_acmi(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == ',' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}


// Calls `each` for every selected frame with its sample, reporting progress every 1 %.
template <class F>
std::size_t for_each_sample(const Recording& rec, Simulation& scratch, const ExportOptions& opt, F&& each) {
  int reported = -1;
  const std::size_t n = for_each_selected(rec, opt.interval_s, [&](const Frame& f, double done) {
    each(f, sample_frame(rec, f, scratch));
    if (opt.progress && static_cast<int>(done * 100.0) != reported) opt.progress(done);
    reported = static_cast<int>(done * 100.0);
  });
  if (opt.progress) opt.progress(1.0);
  return n;
}

// Frames whose step is a multiple of this pick the interval.
std::uint64_t steps_per_interval(const Recording& rec, double interval_s) {
  const double ratio = interval_s / rec.header.step_s;
  return static_cast<std::uint64_t>(ratio >= 1.0 && ratio < 1e15 ? std::llround(ratio) : 1);
}

}  // namespace

std::vector<std::size_t> select_frames(const Recording& rec, double interval_s) {
  const std::uint64_t every = steps_per_interval(rec, interval_s);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < rec.frame_count(); ++i)
    if (rec.frame(i).step % every == 0) out.push_back(i);
  return out;
}

std::size_t for_each_selected(const Recording& rec, double interval_s, const std::function<void(const Frame&, double)>& each) {
  const std::uint64_t every = steps_per_interval(rec, interval_s);
  const std::size_t frames = rec.frame_count();
  std::size_t n = 0;
  for (std::size_t i = 0; i < frames; ++i) {
    const Frame f = rec.frame(i);
    if (f.step % every != 0) continue;
    each(f, static_cast<double>(i) / static_cast<double>(frames));
    ++n;
  }
  return n;
}

TrajectoryPoint sample_frame(const Recording& rec, const Frame& f, Simulation& scratch) {
  scratch.rewind_to(rec.rigid_body_state(f), f.step);
  return sample(scratch);
}

std::string utc_time(const Recording& rec, double timeline_s) {
  const long long ms_total = rec.header.start_unix_ns / 1'000'000 + std::llround(timeline_s * 1000.0);
  const auto whole = static_cast<std::time_t>(ms_total / 1000);
  const int ms = static_cast<int>(std::clamp(ms_total % 1000, 0LL, 999LL));
  std::tm tm{};
  gmtime_r(&whole, &tm);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return buf;
}

// ACMI 2.1: object 0 is the recording (reference time, title), object 1 the aircraft; "T=" is
// longitude|latitude|altitude [deg, deg, m]|roll|pitch|yaw [deg]; events as Event=Message.
std::size_t export_acmi(const Recording& rec, Simulation scratch, std::ostream& out, const ExportOptions& opt) {
  out << "FileType=text/acmi/tacview\nFileVersion=2.1\n";
  out << "0,ReferenceTime=" << utc_time(rec, 0.0) << ",DataSource=flightsim,Title="
      << escape_acmi(rec.header.scenario.empty() ? rec.header.aircraft : rec.header.scenario) << "\n";
  std::size_t next_event = 0;
  bool first = true;
  return for_each_sample(rec, scratch, opt, [&](const Frame& f, const TrajectoryPoint& p) {
    out << '#' << num(rec.timeline_s(f.serial)) << '\n';
    for (; next_event < rec.events.size() && rec.events[next_event].serial <= f.serial; ++next_event) {
      const auto& e = rec.events[next_event].event;
      out << "0,Event=Message|1|" << to_string(e.kind) << ": " << num(e.value) << " (limit " << num(e.limit) << ")\n";
    }
    out << "1,T=" << num(p.longitude_deg) << '|' << num(p.latitude_deg) << '|' << num(p.altitude_m) << '|'
        << num(p.roll_deg) << '|' << num(p.pitch_deg) << '|' << num(p.heading_deg) << ",TAS=" << num(p.tas_mps)
        << ",AOA=" << num(p.alpha_deg) << ",AOS=" << num(p.beta_deg) << ",Mach=" << num(p.mach);
    if (first) out << ",Type=Air+FixedWing,Name=" << escape_acmi(rec.header.aircraft) << ",Pilot=flightsim";
    out << '\n';
    first = false;
  });
}

// KML 2.2 with Google's gx extension: one Placemark whose gx:Track has a <when> per frame, then
// a gx:coord (longitude latitude altitude) and a gx:angles (heading tilt roll, degrees) per
// frame, and the Model it moves. Altitudes are above the WGS-84 ellipsoid (absolute mode reads
// them as above sea level: the geoid undulation, tens of metres, is not removed).
std::size_t export_kml(const Recording& rec, Simulation scratch, std::ostream& out, const ExportOptions& opt) {
  std::string whens, coords, angles;  // KML wants them apart: three lists, kept until the end
  const std::size_t n = for_each_sample(rec, scratch, opt, [&](const Frame& f, const TrajectoryPoint& p) {
    whens += "      <when>" + utc_time(rec, rec.timeline_s(f.serial)) + "</when>\n";
    coords += "      <gx:coord>" + num(p.longitude_deg) + ' ' + num(p.latitude_deg) + ' ' + num(p.altitude_m) + "</gx:coord>\n";
    angles += "      <gx:angles>" + num(p.heading_deg) + ' ' + num(p.pitch_deg) + ' ' + num(p.roll_deg) + "</gx:angles>\n";
  });
  const std::string name = escape_xml(rec.header.aircraft);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<kml xmlns=\"http://www.opengis.net/kml/2.2\" xmlns:gx=\"http://www.google.com/kml/ext/2.2\">\n"
      << "<Document>\n  <name>" << escape_xml(rec.header.scenario.empty() ? rec.header.aircraft : rec.header.scenario)
      << "</name>\n  <Placemark>\n    <name>" << name << "</name>\n    <gx:Track>\n"
      << "      <altitudeMode>absolute</altitudeMode>\n"
      << whens << coords << angles << "      <Model>\n        <Link><href>" << escape_xml(opt.model_href)
      << "</href></Link>\n      </Model>\n    </gx:Track>\n  </Placemark>\n</Document>\n</kml>\n";
  return n;
}

}  // namespace fdm::record
