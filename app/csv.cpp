#include "csv.h"

#include <charconv>
#include <system_error>

namespace flightsim {

void write_csv_header(std::ostream& out, std::span<const std::string_view> names) {
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << names[i];
  out << '\n';
}

void write_csv_row(std::ostream& out, std::span<const double> values) {
  char buf[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto r = std::to_chars(buf, buf + sizeof buf, values[i], std::chars_format::general, 17);
    if (i) out << ',';
    out.write(buf, r.ptr - buf);
  }
  out << '\n';
}

}  // namespace flightsim
