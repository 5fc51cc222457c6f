#pragma once
// Reads a vehicle file (docs/file-formats.md). Throws FileError on anything malformed.
#include <filesystem>
#include <memory>
#include <string_view>

#include "fdm/vehicle.h"

namespace fdm {

std::shared_ptr<const Vehicle> load_vehicle(const std::filesystem::path& file);
/// The same from text in memory; `name` stands for the file in error messages.
std::shared_ptr<const Vehicle> parse_vehicle(std::string_view xml, const std::filesystem::path& name);

}  // namespace fdm
