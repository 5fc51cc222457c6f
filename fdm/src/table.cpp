#include "fdm/table.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fdm {
namespace {
// More breakpoints than this in one bin of the index: the binary search instead.
constexpr std::size_t kMaxStepsPerBin = 3;

void require_size(std::size_t got, std::size_t want, const char* what) {
  if (got != want)
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(want) + " values, found " +
                                std::to_string(got));
}
}  // namespace

Breakpoints::Breakpoints(std::vector<double> values) : values_(std::move(values)) {
  if (values_.empty()) throw std::invalid_argument("table: expected at least one breakpoint, found none");
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (!std::isfinite(values_[i]))
      throw std::invalid_argument("table: breakpoint " + std::to_string(i + 1) + " is not a finite number");
    if (i > 0 && !(values_[i] > values_[i - 1]))
      throw std::invalid_argument("table: breakpoints must be strictly increasing, but breakpoint " +
                                  std::to_string(i + 1) + " is not greater than the one before it");
  }
  build_index();
}

void Breakpoints::build_index() {
  // Two bins per cell: for evenly spread breakpoints a lookup steps past at most one or two.
  const std::size_t n = values_.size();
  if (n < 3) return;  // one cell or none: nothing to search
  const double bins = 2.0 * static_cast<double>(n - 1);
  bins_per_unit_ = bins / (values_.back() - values_.front());
  bins_ = bins;
  if (!(bins_per_unit_ > 0.0) || !std::isfinite(bins_per_unit_) || n > UINT32_MAX) return;
  first_cell_.resize(2 * (n - 1));
  std::size_t cell = 0, most_steps = 0;
  for (std::size_t k = 0; k < first_cell_.size(); ++k) {
    while (cell + 1 <= n - 2 && bin(values_[cell + 1]) < k) ++cell;
    first_cell_[k] = static_cast<std::uint32_t>(cell);
    std::size_t last = cell;  // the last cell whose left breakpoint is in bin k or before
    while (last + 1 <= n - 2 && bin(values_[last + 1]) <= k) ++last;
    most_steps = std::max(most_steps, last - cell);
  }
  if (most_steps > kMaxStepsPerBin) first_cell_.clear(), bins_per_unit_ = 0.0, bins_ = 0.0;
}

std::size_t Breakpoints::search(double x) const {
  // The last breakpoint at or below x (std::upper_bound's minus one), by halving without a
  // data-dependent branch: the compiler makes the choice a conditional move, which the branch
  // predictor cannot miss (it would miss about half of a search's comparisons).
  const double* v = values_.data();
  const double* base = v;
  for (std::size_t len = values_.size(); len > 1;) {
    const std::size_t half = len / 2;
    base = base[half] <= x ? base + half : base;
    len -= half;
  }
  return static_cast<std::size_t>(base - v);
}

Table1D::Table1D(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  require_size(y_.size(), x_.size(), "1-D table");
}

Table2D::Table2D(std::vector<double> x, std::vector<double> y, std::vector<double> values)
    : x_(std::move(x)), y_(std::move(y)), v_(std::move(values)) {
  require_size(v_.size(), x_.size() * y_.size(), "2-D table");
}

double Table2D::operator()(double x, double y) const {
  const std::size_t ny = y_.size();
  const auto cx = x_.locate(x);
  const auto cy = y_.locate(y);
  const std::size_t i1 = std::min(cx.index + 1, x_.size() - 1), j1 = std::min(cy.index + 1, ny - 1);
  auto at = [&](std::size_t i, std::size_t j) { return v_[i * ny + j]; };
  const double lo = table_lerp(at(cx.index, cy.index), at(cx.index, j1), cy.fraction);
  const double hi = table_lerp(at(i1, cy.index), at(i1, j1), cy.fraction);
  return table_lerp(lo, hi, cx.fraction);
}

Table3D::Table3D(std::vector<double> x, std::vector<double> y, std::vector<double> z, std::vector<double> values)
    : x_(std::move(x)), y_(std::move(y)), z_(std::move(z)), v_(std::move(values)) {
  require_size(v_.size(), x_.size() * y_.size() * z_.size(), "3-D table");
}

double Table3D::operator()(double x, double y, double z) const {
  const std::size_t ny = y_.size(), nz = z_.size();
  const auto cx = x_.locate(x);
  const auto cy = y_.locate(y);
  const auto cz = z_.locate(z);
  const std::size_t i1 = std::min(cx.index + 1, x_.size() - 1);
  const std::size_t j1 = std::min(cy.index + 1, ny - 1), k1 = std::min(cz.index + 1, nz - 1);
  auto at = [&](std::size_t i, std::size_t j, std::size_t k) { return v_[(i * ny + j) * nz + k]; };
  auto plane = [&](std::size_t i) {
    const double lo = table_lerp(at(i, cy.index, cz.index), at(i, cy.index, k1), cz.fraction);
    const double hi = table_lerp(at(i, j1, cz.index), at(i, j1, k1), cz.fraction);
    return table_lerp(lo, hi, cy.fraction);
  };
  return table_lerp(plane(cx.index), plane(i1), cx.fraction);
}

}  // namespace fdm
