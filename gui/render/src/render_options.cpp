#include "render/render_options.h"

#include <charconv>
#include <cmath>

namespace flightsim::render {
namespace {

template <class T>
T number(const std::string& text, const std::string& option) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size())
    throw UsageError(option + ": expected a number, found '" + text + "'");
  return v;
}

void parse_size(const std::string& text, RenderOptions& o) {
  const auto x = text.find('x');
  if (x == std::string::npos) throw UsageError("--size: expected WxH (e.g. 1280x720), found '" + text + "'");
  o.width = number<int>(text.substr(0, x), "--size width");
  o.height = number<int>(text.substr(x + 1), "--size height");
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
    throw UsageError("--size: expected 16..8192 pixels each way, found '" + text + "'");
}

double parse_time_of_day(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw UsageError("--time-of-day: expected HH:MM, found '" + text + "'");
  const int h = number<int>(text.substr(0, colon), "--time-of-day hours");
  const int m = number<int>(text.substr(colon + 1), "--time-of-day minutes");
  if (h < 0 || h > 23 || m < 0 || m > 59) throw UsageError("--time-of-day: expected 00:00..23:59, found '" + text + "'");
  return h + m / 60.0;
}

void parse_look(const std::string& text, RenderOptions& o) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) throw UsageError("--look-deg: expected YAW,PITCH in degrees (e.g. -45,10), found '" + text + "'");
  o.look_yaw_deg = number<double>(text.substr(0, comma), "--look-deg yaw");
  o.look_pitch_deg = number<double>(text.substr(comma + 1), "--look-deg pitch");
  if (std::abs(o.look_yaw_deg) > scene::kHeadYawLimitDeg || std::abs(o.look_pitch_deg) > scene::kHeadPitchLimitDeg)
    throw UsageError("--look-deg: expected a yaw within +-160 and a pitch within +-60 deg, found '" + text + "'");
}

}  // namespace

const char* render_usage() {
  return "usage: flightsim-render (SCENARIO.xml [--at-time S] | --replay FILE.flrec --time S)\n"
         "                        [--view cockpit|chase|orbit|tower] [--size WxH] [--time-of-day HH:MM]\n"
         "                        [--day-of-year N] [--look-deg YAW,PITCH] -o OUT.png\n";
}

RenderOptions parse_render_options(const std::vector<std::string>& args) {
  RenderOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + ": expected a value after it, found the end of the line");
      return args[++i];
    };
    if (a == "--at-time" || a == "--time") {
      o.at_time_s = number<double>(value(), a);
      if (o.at_time_s < 0.0) throw UsageError("--at-time: expected 0 or more seconds");
    } else if (a == "--view") {
      const std::string& v = value();
      const auto view = scene::view_from_name(v);
      if (!view) throw UsageError("--view: expected cockpit, chase, orbit or tower, found '" + v + "'");
      o.view = *view;
    } else if (a == "--size") {
      parse_size(value(), o);
    } else if (a == "--time-of-day") {
      o.time_of_day_h = parse_time_of_day(value());
    } else if (a == "--day-of-year") {
      o.day_of_year = number<int>(value(), a);
      if (o.day_of_year < 1 || o.day_of_year > 366) throw UsageError("--day-of-year: expected 1..366");
    } else if (a == "--look-deg") {
      parse_look(value(), o);
    } else if (a == "--replay") {
      o.replay = value();
    } else if (a == "-o") {
      o.output = value();
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + a + "'");
    } else if (o.scenario.empty()) {
      o.scenario = a;
    } else {
      throw UsageError("expected one scenario file, found a second: '" + a + "'");
    }
  }
  if (o.scenario.empty() == o.replay.empty())
    throw UsageError(o.scenario.empty() ? "expected a scenario file or --replay FILE.flrec"
                                        : "expected a scenario file or --replay FILE.flrec, not both");
  if (o.output.empty()) throw UsageError("expected -o OUT.png");
  return o;
}

}  // namespace flightsim::render
