#include "codec.h"

#include <array>
#include <cstring>

namespace fdm::record::codec {
namespace {

constexpr std::array<double Controls::*, 10> kAxes{
    &Controls::pitch,      &Controls::roll,        &Controls::yaw,   &Controls::throttle,  &Controls::mixture,
    &Controls::collective, &Controls::brake_left, &Controls::brake_right, &Controls::flaps, &Controls::pitch_trim};
constexpr std::uint16_t kParkingBrakeBit = 1u << 10, kMagnetosBit = 1u << 11, kStarterBit = 1u << 12;
constexpr std::uint16_t kAllControls = (1u << 13) - 1;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }  // -0.0 and NaNs too

void put_vec(ByteWriter& w, const double* v, int n) {
  for (int i = 0; i < n; ++i) w.f64(v[i]);
}
void get_vec(ByteReader& r, double* v, int n) {
  for (int i = 0; i < n; ++i) v[i] = r.f64();
}

template <std::size_t N>
std::array<char, N> fixed_string(const std::string& s) {
  std::array<char, N> a{};
  std::memcpy(a.data(), s.data(), std::min(s.size(), N - 1));
  return a;
}

}  // namespace

void put_controls(ByteWriter& w, const Controls& c, const Controls& base) {
  std::uint16_t mask = 0;
  for (std::size_t i = 0; i < kAxes.size(); ++i)
    if (!same_bits(c.*kAxes[i], base.*kAxes[i])) mask |= static_cast<std::uint16_t>(1u << i);
  if (c.parking_brake != base.parking_brake) mask |= kParkingBrakeBit;
  if (c.magnetos != base.magnetos) mask |= kMagnetosBit;
  if (c.starter != base.starter) mask |= kStarterBit;
  w.u16(mask);
  for (std::size_t i = 0; i < kAxes.size(); ++i)
    if (mask & (1u << i)) w.f64(c.*kAxes[i]);
  if (mask & kParkingBrakeBit) w.u8(c.parking_brake);
  if (mask & kMagnetosBit) w.u32(static_cast<std::uint32_t>(c.magnetos));
  if (mask & kStarterBit) w.u8(c.starter);
}

Controls get_controls(ByteReader& r, const Controls& base) {
  Controls c = base;
  const std::uint16_t mask = r.u16();
  if (mask & ~kAllControls) throw DecodeError("a controls mask below 0x2000", std::to_string(mask));
  for (std::size_t i = 0; i < kAxes.size(); ++i)
    if (mask & (1u << i)) c.*kAxes[i] = r.f64();
  if (mask & kParkingBrakeBit) c.parking_brake = r.below(2, "parking brake") != 0;
  if (mask & kMagnetosBit) c.magnetos = static_cast<int>(r.u32());
  if (mask & kStarterBit) c.starter = r.below(2, "starter") != 0;
  return c;
}

void put_state(ByteWriter& w, const rt::PlainState& s) {
  put_vec(w, s.pos_ecef_m.data(), 3);
  put_vec(w, s.att_ecef_wxyz.data(), 4);
  put_vec(w, s.vel_body_mps.data(), 3);
  put_vec(w, s.omega_body_rps.data(), 3);
  w.u8(static_cast<std::uint8_t>(s.component_count));
  put_vec(w, s.components.data(), static_cast<int>(s.component_count));
}

void get_state(ByteReader& r, rt::PlainState& s) {
  get_vec(r, s.pos_ecef_m.data(), 3);
  get_vec(r, s.att_ecef_wxyz.data(), 4);
  get_vec(r, s.vel_body_mps.data(), 3);
  get_vec(r, s.omega_body_rps.data(), 3);
  s.component_count = r.below(kMaxComponentStates + 1, "component state count");
  get_vec(r, s.components.data(), static_cast<int>(s.component_count));
}

void put_initial(ByteWriter& w, const rt::PlainInitialConditions& ic) {
  w.f64(ic.latitude_rad);
  w.f64(ic.longitude_rad);
  w.f64(ic.height_m);
  put_vec(w, ic.vel_ned_mps.data(), 3);
  w.u8(ic.has_airspeed);
  for (double v : {ic.airspeed_mps, ic.alpha_rad, ic.beta_rad, ic.roll_rad, ic.pitch_rad, ic.heading_rad}) w.f64(v);
  put_vec(w, ic.omega_body_rps.data(), 3);
  w.u8(ic.in_flight);
  w.u8(static_cast<std::uint8_t>(ic.component_count));
  put_vec(w, ic.components.data(), static_cast<int>(ic.component_count));
}

rt::PlainInitialConditions get_initial(ByteReader& r) {
  rt::PlainInitialConditions ic;
  ic.latitude_rad = r.finite_f64("latitude");
  ic.longitude_rad = r.finite_f64("longitude");
  ic.height_m = r.finite_f64("height");
  for (double& v : ic.vel_ned_mps) v = r.finite_f64("velocity");
  ic.has_airspeed = r.below(2, "airspeed flag") != 0;
  for (double* v : {&ic.airspeed_mps, &ic.alpha_rad, &ic.beta_rad, &ic.roll_rad, &ic.pitch_rad, &ic.heading_rad})
    *v = r.finite_f64("initial condition");
  for (double& v : ic.omega_body_rps) v = r.finite_f64("body rate");
  ic.in_flight = r.below(2, "in-flight flag") != 0;
  ic.component_count = r.below(kMaxComponentStates + 1, "initial component state count");
  get_vec(r, ic.components.data(), static_cast<int>(ic.component_count));
  return ic;
}

void put_header(ByteWriter& w, const RecordingHeader& h) {
  w.str(h.aircraft);
  w.str(h.vehicle_file);
  w.u32(h.vehicle_crc32);
  w.u64(h.vehicle_bytes);
  w.str(h.scenario);
  w.str(h.scenario_file);
  w.u32(h.scenario_crc32);
  w.u64(h.scenario_bytes);
  w.u8(static_cast<std::uint8_t>(h.earth));
  w.f64(h.isa_offset_K);
  w.u32(static_cast<std::uint32_t>(h.wind.size()));
  for (const auto& l : h.wind) {
    w.f64(l.altitude_m);
    put_vec(w, l.wind_ned_mps.data(), 3);
  }
  put_initial(w, h.initial);
  for (double v : {h.step_s, h.frame_s, h.output_interval_s, h.limits.max_speed_mps, h.limits.max_rate_rps}) w.f64(v);
  w.u64(static_cast<std::uint64_t>(h.start_unix_ns));
}

RecordingHeader get_header(ByteReader& r) {
  RecordingHeader h;
  h.aircraft = r.str();
  h.vehicle_file = r.str();
  h.vehicle_crc32 = r.u32();
  h.vehicle_bytes = r.u64();
  h.scenario = r.str();
  h.scenario_file = r.str();
  h.scenario_crc32 = r.u32();
  h.scenario_bytes = r.u64();
  h.earth = static_cast<EarthKind>(r.below(4, "earth model"));
  h.isa_offset_K = r.finite_f64("ISA offset");
  const std::uint32_t layers = r.u32();
  if (layers > r.remaining() / 32) throw DecodeError("a wind layer count that fits the header", std::to_string(layers));
  for (std::uint32_t i = 0; i < layers; ++i) {
    WindProfile::Layer l;
    l.altitude_m = r.finite_f64("wind layer altitude");
    for (int k = 0; k < 3; ++k) l.wind_ned_mps[k] = r.finite_f64("wind");
    h.wind.push_back(l);
  }
  h.initial = get_initial(r);
  for (double* v : {&h.step_s, &h.frame_s, &h.output_interval_s, &h.limits.max_speed_mps, &h.limits.max_rate_rps})
    *v = r.finite_f64("rate or limit");
  if (!(h.step_s > 0.0) || !(h.frame_s > 0.0) || !(h.output_interval_s >= 0.0))
    throw DecodeError("a positive step, frame and output interval",
                      std::to_string(h.step_s) + " s, " + std::to_string(h.frame_s) + " s, " + std::to_string(h.output_interval_s) + " s");
  h.start_unix_ns = static_cast<std::int64_t>(r.u64());
  return h;
}

void put_command(ByteWriter& w, const rt::CommandRecord& c) {
  w.u64(c.serial);
  w.u8(static_cast<std::uint8_t>(c.kind));
  w.u8(c.accepted);
  w.f64(c.value);
  w.u8(static_cast<std::uint8_t>(c.freezes.position | c.freezes.attitude << 1 | c.freezes.fuel << 2));
  put_initial(w, c.initial);
  w.str(c.vehicle_name.data());
}

rt::CommandRecord get_command(ByteReader& r) {
  rt::CommandRecord c;
  c.serial = r.u64();
  c.kind = static_cast<rt::Command::Kind>(r.below(10, "command"));
  c.accepted = r.below(2, "accepted flag") != 0;
  c.value = r.f64();
  const std::uint8_t f = r.below(8, "freezes");
  c.freezes = {(f & 1) != 0, (f & 2) != 0, (f & 4) != 0};
  c.initial = get_initial(r);
  c.vehicle_name = fixed_string<48>(r.str());
  return c;
}

void put_event(ByteWriter& w, const rt::EventRecord& e) {
  w.u64(e.serial);
  w.u8(static_cast<std::uint8_t>(e.event.kind));
  for (double v : {e.event.time_s, e.event.value, e.event.limit}) w.f64(v);
}

rt::EventRecord get_event(ByteReader& r) {
  rt::EventRecord e;
  e.serial = r.u64();
  e.event.kind = static_cast<rt::EventKind>(r.below(7, "event"));  // 6, strut over-travel: version 3
  e.event.time_s = r.f64();
  e.event.value = r.f64();
  e.event.limit = r.f64();
  return e;
}

void put_fault(ByteWriter& w, const rt::FaultRecord& f) {
  w.u64(f.serial);
  w.str(f.fault.variable.data());
  w.f64(f.fault.time_s);
  w.u64(f.fault.step);
  w.f64(f.fault.value);
  put_controls(w, f.fault.inputs, Controls{});
}

rt::FaultRecord get_fault(ByteReader& r) {
  rt::FaultRecord f;
  f.serial = r.u64();
  f.fault.active = true;
  f.fault.variable = fixed_string<48>(r.str());
  f.fault.time_s = r.f64();
  f.fault.step = r.u64();
  f.fault.value = r.f64();
  f.fault.inputs = get_controls(r, Controls{});
  return f;
}

void put_moment(ByteWriter& w, const rt::MomentRecord& r) {
  const rt::Moment& m = r.moment;
  w.u64(r.serial);
  w.u8(r.complete);
  w.u64(m.step);
  put_state(w, m.state);
  w.u8(static_cast<std::uint8_t>(m.discrete_count));
  put_vec(w, m.discrete.data(), static_cast<int>(m.discrete_count));
  w.u8(static_cast<std::uint8_t>(m.tank_count));
  put_vec(w, m.fuel_kg.data(), static_cast<int>(m.tank_count));
  put_controls(w, m.controls, Controls{});
  w.u8(static_cast<std::uint8_t>(m.freezes.position | m.freezes.attitude << 1 | m.freezes.fuel << 2));
}

rt::MomentRecord get_moment(ByteReader& r) {
  rt::MomentRecord out;
  rt::Moment& m = out.moment;
  out.serial = r.u64();
  out.complete = r.below(2, "moment complete flag") != 0;
  m.step = r.u64();
  get_state(r, m.state);
  m.discrete_count = r.below(rt::kMaxDiscreteStates + 1, "discrete state count");
  get_vec(r, m.discrete.data(), static_cast<int>(m.discrete_count));
  m.tank_count = r.below(rt::kMaxFuelTanks + 1, "fuel tank count");
  get_vec(r, m.fuel_kg.data(), static_cast<int>(m.tank_count));
  m.controls = get_controls(r, Controls{});
  const std::uint8_t f = r.below(8, "freezes");
  m.freezes = {(f & 1) != 0, (f & 2) != 0, (f & 4) != 0};
  return out;
}

}  // namespace fdm::record::codec
