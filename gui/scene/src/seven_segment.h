#pragma once
// Seven-segment digits as rectangles: the runway designators and the instruments' numbers.
#include <array>
#include <string>

namespace flightsim::scene {

/// The width of `digits` laid out `width` wide each with `gap` between them.
inline double seven_segment_width(const std::string& digits, double width, double gap) {
  const double n = static_cast<double>(digits.size());
  return n > 0 ? n * width + (n - 1.0) * gap : 0.0;
}

/// Calls rect(x0, x1, y0, y1) for every lit segment of `digits` (0-9; others are skipped but
/// keep their place), x to the right and y up from the text's lower left corner.
template <class Rect>
void seven_segment(const std::string& digits, double height, double width, double stroke, double gap, Rect rect) {
  // Segments: a top, b upper right, c lower right, d bottom, e lower left, f upper left, g middle
  // (bit 0 = a).
  static constexpr std::array<unsigned, 10> kSegments = {0x3f, 0x06, 0x5b, 0x4f, 0x66, 0x6d, 0x7d, 0x07, 0x7f, 0x6f};
  double l = 0.0;
  for (char ch : digits) {
    if (ch >= '0' && ch <= '9') {
      const unsigned seg = kSegments[static_cast<std::size_t>(ch - '0')];
      const double r = l + width, mid = 0.5 * height;
      if (seg & 0x01) rect(l, r, height - stroke, height);
      if (seg & 0x02) rect(r - stroke, r, mid, height);
      if (seg & 0x04) rect(r - stroke, r, 0.0, mid);
      if (seg & 0x08) rect(l, r, 0.0, stroke);
      if (seg & 0x10) rect(l, l + stroke, 0.0, mid);
      if (seg & 0x20) rect(l, l + stroke, mid, height);
      if (seg & 0x40) rect(l, r, mid - 0.5 * stroke, mid + 0.5 * stroke);
    }
    l += width + gap;
  }
}

}  // namespace flightsim::scene
