#include "fdm/rt/latency_histogram.h"

#include <algorithm>
#include <cmath>

namespace fdm::rt {

int LatencyHistogram::bin_of(std::int64_t ns) {
  if (ns <= 1) return 0;
  const int b = static_cast<int>(std::log2(static_cast<double>(ns)) * kBinsPerOctave);
  return std::clamp(b, 0, kBins - 1);
}

std::int64_t LatencyHistogram::upper_edge(int bin) {
  return static_cast<std::int64_t>(std::ceil(std::exp2(static_cast<double>(bin + 1) / kBinsPerOctave)));
}

void LatencyHistogram::record(std::int64_t ns) {
  ns = std::max<std::int64_t>(ns, 0);
  ++bins_[static_cast<std::size_t>(bin_of(ns))];
  ++count_;
  max_ = std::max(max_, ns);
}

std::int64_t LatencyHistogram::percentile(double q) const {
  if (count_ == 0) return 0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[static_cast<std::size_t>(b)];
    if (seen >= std::max<std::uint64_t>(rank, 1)) return std::min(upper_edge(b), max_);
  }
  return max_;
}

}  // namespace fdm::rt
