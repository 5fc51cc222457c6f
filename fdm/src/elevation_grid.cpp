#include "fdm/elevation_grid.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fdm/file_error.h"

namespace fdm {
namespace {

std::string side_text(std::uintmax_t side) { return std::to_string(side) + " x " + std::to_string(side); }

}  // namespace

ElevationImage read_r16(const std::filesystem::path& file) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (ec) throw FileError(file, 0, "", "a readable .r16 elevation file", "none (" + ec.message() + ")");
  constexpr auto max_side = static_cast<std::uintmax_t>(kMaxElevationSide);
  if (bytes > 2 * max_side * max_side)
    throw FileError(file, 0, "", "at most " + side_text(max_side) + " 16-bit samples (" +
                                     std::to_string(2 * max_side * max_side) + " bytes)",
                    std::to_string(bytes) + " bytes");
  const auto side = static_cast<std::uintmax_t>(std::llround(std::sqrt(static_cast<double>(bytes / 2))));
  if (bytes % 2 != 0 || side * side * 2 != bytes)
    throw FileError(file, 0, "", "a square grid of 16-bit samples (2 side^2 bytes)",
                    std::to_string(bytes) + " bytes, which is not one");
  if (side < 2) throw FileError(file, 0, "", "at least 2 x 2 samples", side_text(side));
  std::ifstream in(file, std::ios::binary);
  std::vector<unsigned char> raw(bytes);
  if (!in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(bytes)))
    throw FileError(file, 0, "", std::to_string(bytes) + " readable bytes", "a read error");
  ElevationImage img;
  img.width = img.height = static_cast<int>(side);
  img.samples.resize(side * side);
  // The file's first row is the north edge; ours is the south edge.
  for (std::uintmax_t r = 0; r < side; ++r)
    for (std::uintmax_t c = 0; c < side; ++c) {
      const std::size_t k = 2 * ((side - 1 - r) * side + c);
      img.samples[r * side + c] = static_cast<std::uint16_t>(raw[k] | (raw[k + 1] << 8));
    }
  return img;
}

ElevationGrid::ElevationGrid(int side, double size_m, std::vector<double> heights_m)
    : side_(side), size_m_(size_m), h_(std::move(heights_m)) {
  if (side < 2 || !(size_m > 0.0) || h_.size() != static_cast<std::size_t>(side) * side)
    throw std::invalid_argument("ElevationGrid: needs side >= 2, size > 0 and side^2 heights");
}

ElevationGrid ElevationGrid::from_image(const ElevationImage& image, double size_m, double min_m, double max_m) {
  if (image.width != image.height || image.samples.size() != static_cast<std::size_t>(image.width) * image.height)
    throw std::invalid_argument("ElevationGrid::from_image: needs a square image");
  std::vector<double> h(image.samples.size());
  for (std::size_t k = 0; k < h.size(); ++k) h[k] = min_m + image.samples[k] / 65535.0 * (max_m - min_m);
  return ElevationGrid(image.width, size_m, std::move(h));
}

Eigen::Vector2d ElevationGrid::node_en(int column, int row) const {
  return {-0.5 * size_m_ + column * spacing_m(), -0.5 * size_m_ + row * spacing_m()};
}

double ElevationGrid::height_at(const Eigen::Vector2d& en_m) const {
  const double top = static_cast<double>(side_ - 1);
  // Grid coordinates, clamped to the edge (NaN to the corner: g > 0 is false for it).
  const auto grid = [&](double v) {
    const double g = (v + 0.5 * size_m_) / spacing_m();
    return g > 0.0 ? std::min(g, top) : 0.0;
  };
  const double x = grid(en_m.x()), y = grid(en_m.y());
  const int c = std::min(static_cast<int>(x), side_ - 2), r = std::min(static_cast<int>(y), side_ - 2);
  const double u = x - c, v = y - r;
  const double south = node_height_m(c, r) + u * (node_height_m(c + 1, r) - node_height_m(c, r));
  const double north = node_height_m(c, r + 1) + u * (node_height_m(c + 1, r + 1) - node_height_m(c, r + 1));
  return south + v * (north - south);
}

}  // namespace fdm
