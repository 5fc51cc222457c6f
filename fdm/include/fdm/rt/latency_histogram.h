#pragma once
// Running percentiles of durations without allocation: a histogram with 8 logarithmic bins per
// octave (bins 9 % wide) from 1 ns to about 2^40 ns (18 minutes). Percentiles are reported as
// the upper edge of their bin, so they overstate by at most 9 %; the maximum is exact.
#include <array>
#include <cstdint>

namespace fdm::rt {

class LatencyHistogram {
 public:
  static constexpr int kBinsPerOctave = 8;
  static constexpr int kBins = 40 * kBinsPerOctave;

  void record(std::int64_t ns);
  /// The duration below which a fraction `q` (0..1) of the samples lie; 0 with no samples.
  std::int64_t percentile(double q) const;
  std::int64_t max() const { return max_; }
  std::uint64_t count() const { return count_; }
  void clear() { *this = LatencyHistogram{}; }

 private:
  static int bin_of(std::int64_t ns);
  static std::int64_t upper_edge(int bin);

  std::array<std::uint32_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t max_ = 0;
};

}  // namespace fdm::rt
