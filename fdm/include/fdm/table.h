#pragma once
// Linear interpolation in 1, 2 and 3 dimensions, clamped to the end breakpoints.
// The breakpoint search goes through a uniform-grid index (one multiplication and a step or two),
// or, where the breakpoints are too unevenly spaced for one, a binary search: O(log n).
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace fdm {

/// A strictly increasing list of breakpoints and the lookup of the cell holding a value.
class Breakpoints {
 public:
  explicit Breakpoints(std::vector<double> values);  // throws std::invalid_argument

  std::size_t size() const { return values_.size(); }
  const std::vector<double>& values() const { return values_; }

  /// The lower index i of the interval [x_i, x_i+1] holding x (clamped) and the weight of x_i+1.
  struct Cell {
    std::size_t index;
    double fraction;
  };
  inline Cell locate(double x) const;
  /// Whether locate() goes through the uniform-grid index (false: the binary search).
  bool indexed() const { return !first_cell_.empty(); }

 private:
  inline std::size_t bin(double x) const;
  std::size_t search(double x) const;  // the binary search, for any x in (front, back)
  void build_index();

  std::vector<double> values_;
  // The uniform-grid index: [front, back] cut into equal bins; first_cell_[k] is the last cell
  // whose left breakpoint lies in a bin before k, so x's cell is that one or one of the few after it.
  std::vector<std::uint32_t> first_cell_;
  double bins_per_unit_ = 0.0;
  double bins_ = 0.0;  // first_cell_.size()
};

/// a + (b - a) t, exact at both ends: a + (b - a) * 1 can differ from b by an ulp, and a
/// clamped lookup must return the end value itself.
inline double table_lerp(double a, double b, double t) { return t == 1.0 ? b : a + (b - a) * t; }

class Table1D {
 public:
  Table1D(std::vector<double> x, std::vector<double> y);
  // Inline: a step makes about a hundred lookups, most of them a few instructions long.
  double operator()(double x) const { return y_.size() == 1 ? y_[0] : at(x_.locate(x)); }
  /// The value in the cell of x().locate(x) (or of an equal list of breakpoints' locate(x)).
  double at(Breakpoints::Cell c) const {
    return y_.size() == 1 ? y_[0] : table_lerp(y_[c.index], y_[c.index + 1], c.fraction);
  }
  const Breakpoints& x() const { return x_; }

 private:
  Breakpoints x_;
  std::vector<double> y_;
};

/// values are row-major: values[i * ny + j] is at (x_i, y_j).
class Table2D {
 public:
  Table2D(std::vector<double> x, std::vector<double> y, std::vector<double> values);
  double operator()(double x, double y) const;

 private:
  Breakpoints x_, y_;
  std::vector<double> v_;
};

/// values[(i * ny + j) * nz + k] is at (x_i, y_j, z_k).
class Table3D {
 public:
  Table3D(std::vector<double> x, std::vector<double> y, std::vector<double> z, std::vector<double> values);
  double operator()(double x, double y, double z) const;

 private:
  Breakpoints x_, y_, z_;
  std::vector<double> v_;
};

// The bin of x in (front, back): it never decreases as x grows (a rounded subtraction, a product
// by a positive constant and the truncation are each monotonic), which is all the index relies on.
inline std::size_t Breakpoints::bin(double x) const {
  const double k = (x - values_.front()) * bins_per_unit_;
  // Through a signed integer: one instruction, where a conversion to std::size_t takes several.
  return k < bins_ ? static_cast<std::size_t>(static_cast<std::int64_t>(k)) : first_cell_.size() - 1;
}

inline Breakpoints::Cell Breakpoints::locate(double x) const {
  const std::size_t n = values_.size();
  if (n == 1 || !(x > values_.front())) return {0, 0.0};  // also catches NaN: clamp low
  if (x >= values_.back()) return {n - 2, 1.0};
  // The last breakpoint at or below x: from the first candidate of x's bin, the next breakpoints
  // while they are at or below x (at most kMaxStepsPerBin; v[n-1] > x ends the walk).
  const double* v = values_.data();
  std::size_t i = 0;
  if (indexed()) {
    i = first_cell_[bin(x)];
    while (v[i + 1] <= x) ++i;
  } else if (n > 2) {
    i = search(x);
  }  // two breakpoints: the one cell, 0 (x is inside it here)
  return {i, (x - v[i]) / (v[i + 1] - v[i])};
}

}  // namespace fdm
