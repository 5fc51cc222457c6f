#pragma once
// The readers' contract, shared by the fuzz targets: for any input a reader returns a valid
// object or throws fdm::FileError whose message starts with the file name it was given. Any other
// exception escapes (libFuzzer reports it); a broken contract aborts with a message.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "fdm/file_error.h"

namespace flightsim::fuzz {

[[noreturn]] inline void contract_violation(const char* what, std::string_view detail = {}) {
  std::fprintf(stderr, "fuzz: contract violated: %s: %.*s\n", what, static_cast<int>(detail.size()), detail.data());
  std::abort();
}

/// Runs `parse_and_check` (which parses the input as file `name` and checks what it accepted);
/// a FileError it throws must be well formed.
template <class F>
void expect_value_or_file_error(const std::filesystem::path& name, F&& parse_and_check) {
  try {
    parse_and_check();
  } catch (const fdm::FileError& e) {
    const std::string_view msg = e.what();
    if (msg.empty()) contract_violation("empty FileError message");
    if (!msg.starts_with(name.string())) contract_violation("FileError message does not start with the file name", msg);
    if (e.file() != name) contract_violation("FileError names another file", e.file().string());
  }
}

}  // namespace flightsim::fuzz
