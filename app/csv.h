#pragma once
// CSV output with full double precision (17 significant digits round-trip any double).
#include <ostream>
#include <span>
#include <string_view>

namespace flightsim {

void write_csv_header(std::ostream& out, std::span<const std::string_view> names);
void write_csv_row(std::ostream& out, std::span<const double> values);

}  // namespace flightsim
