#pragma once
// A user's elevation model: a square grid of heights [m] over a square of the local plane
// (east, north) centred on the airfield reference point, sampled bilinearly. The heightfield
// (heightfield_terrain.h) takes its node heights from it instead of the generated hills.
//
// Files: a scenario names one (docs/file-formats.md, <terrain><elevation>). The FDM reads the raw
// `.r16` format itself (read_r16); other formats (16-bit PNG) come through a decoder the
// application supplies (ElevationDecoder), so that fdm/ needs no image library.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace fdm {

/// 16-bit grey samples as decoded from a file: rows south to north, columns west to east
/// (an image's bottom row first).
struct ElevationImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> samples;  // width * height, row-major
};

/// Decodes an image file to 16-bit samples; throws (FileError or std::runtime_error) when it
/// cannot. Supplied by the application (the OSG one in gui/scene/elevation_image.h).
using ElevationDecoder = std::function<ElevationImage(const std::filesystem::path&)>;

/// The largest side accepted, in samples: 8193^2 heights are 0.5 GiB as doubles.
inline constexpr int kMaxElevationSide = 8193;

/// Reads a `.r16` file: little-endian uint16, square, side = sqrt(bytes / 2), the first row the
/// northern edge (as an image's top row). Throws FileError naming the file when it is missing,
/// not square, smaller than 2 x 2 or larger than kMaxElevationSide a side.
ElevationImage read_r16(const std::filesystem::path& file);

class ElevationGrid {
 public:
  /// side x side heights [m], row-major, rows south to north; the nodes span size_m in east and
  /// north, centred on the reference point. Requires side >= 2 and size_m > 0.
  ElevationGrid(int side, double size_m, std::vector<double> heights_m);
  /// A 16-bit image mapped to heights: sample v -> min + v / 65535 (max - min). Square images only.
  static ElevationGrid from_image(const ElevationImage& image, double size_m, double min_m, double max_m);

  int side() const { return side_; }
  double size_m() const { return size_m_; }
  double spacing_m() const { return size_m_ / (side_ - 1); }
  /// The local plane position of node (column, row).
  Eigen::Vector2d node_en(int column, int row) const;
  double node_height_m(int column, int row) const {
    return h_[static_cast<std::size_t>(row) * side_ + column];
  }
  /// Bilinear interpolation between the four surrounding nodes; outside the grid, its edge.
  double height_at(const Eigen::Vector2d& en_m) const;

 private:
  int side_;
  double size_m_;
  std::vector<double> h_;
};

}  // namespace fdm
