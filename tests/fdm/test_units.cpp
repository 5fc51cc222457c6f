// Unit conversion at the file boundary (fdm/units.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fdm/units.h"

namespace {

using fdm::find_unit;
using fdm::Quantity;
using fdm::UnitConversion;

// Every quantity, with its SI unit as spelled in files (written out here, not taken from the library).
const std::vector<std::pair<Quantity, std::string>> kSi{
    {Quantity::Dimensionless, "1"},      {Quantity::Length, "m"},
    {Quantity::Area, "m2"},              {Quantity::Volume, "m3"},
    {Quantity::Mass, "kg"},              {Quantity::Inertia, "kg*m2"},
    {Quantity::FirstMoment, "kg*m"},     {Quantity::Time, "s"},
    {Quantity::Velocity, "m/s"},         {Quantity::Acceleration, "m/s2"},
    {Quantity::Angle, "rad"},            {Quantity::AngularRate, "rad/s"},
    {Quantity::PerAngle, "1/rad"},       {Quantity::Force, "N"},
    {Quantity::Moment, "N*m"},           {Quantity::Pressure, "Pa"},
    {Quantity::Density, "kg/m3"},        {Quantity::TemperatureDifference, "K"},
    {Quantity::Temperature, "K"},        {Quantity::Power, "W"},
    {Quantity::Stiffness, "N/m"},        {Quantity::Damping, "N*s/m"},
};

UnitConversion get(Quantity q, const std::string& unit) {
  const std::optional<UnitConversion> c = find_unit(q, unit);
  EXPECT_TRUE(c.has_value()) << "unit '" << unit << "' of " << fdm::quantity_name(q) << " not found";
  return c.value_or(UnitConversion{std::nan(""), std::nan("")});
}

double rel(double got, double want) { return std::abs(got - want) / std::abs(want); }

TEST(Units, EveryQuantityIsListed) {
  // The list above covers the whole enum (Dimensionless .. Damping are consecutive).
  ASSERT_EQ(kSi.size(), static_cast<std::size_t>(Quantity::Damping) + 1);
  for (std::size_t i = 0; i < kSi.size(); ++i) EXPECT_EQ(static_cast<std::size_t>(kSi[i].first), i);
}

TEST(Units, SiUnitIsExactlyOne) {
  for (const auto& [q, si] : kSi) {
    SCOPED_TRACE(fdm::quantity_name(q));
    const UnitConversion c = get(q, si);
    EXPECT_EQ(c.scale, 1.0);
    EXPECT_EQ(c.offset, 0.0);
    // An empty unit string means the SI unit.
    const UnitConversion e = get(q, "");
    EXPECT_EQ(e.scale, 1.0);
    EXPECT_EQ(e.offset, 0.0);
    EXPECT_EQ(c.to_si(123.456), 123.456);
  }
}

// Exact definitions (international foot, knot, ...) must come out to the last ulp or so:
// 1e-15 relative (5 ulp) where the factor is a product of exact decimal constants.
TEST(Units, KnownConversionFactors) {
  EXPECT_EQ(get(Quantity::Length, "ft").scale, 0.3048);
  EXPECT_EQ(get(Quantity::Length, "in").scale, 0.0254);
  EXPECT_EQ(get(Quantity::Length, "nmi").scale, 1852.0);
  EXPECT_LE(rel(get(Quantity::Area, "ft2").scale, 0.09290304), 1e-15);
  EXPECT_LE(rel(get(Quantity::Velocity, "kt").scale, 1852.0 / 3600.0), 1e-15);
  EXPECT_LE(rel(get(Quantity::Velocity, "ft/s").scale, 0.3048), 1e-15);
  EXPECT_LE(rel(get(Quantity::Velocity, "km/h").scale, 1.0 / 3.6), 1e-15);
  EXPECT_LE(rel(get(Quantity::Angle, "deg").scale, std::numbers::pi / 180.0), 1e-15);
  EXPECT_LE(rel(get(Quantity::AngularRate, "deg/s").scale, std::numbers::pi / 180.0), 1e-15);
  EXPECT_LE(rel(get(Quantity::AngularRate, "rpm").scale, 2.0 * std::numbers::pi / 60.0), 1e-15);
  EXPECT_LE(rel(get(Quantity::PerAngle, "1/deg").scale, 180.0 / std::numbers::pi), 1e-15);
  EXPECT_EQ(get(Quantity::Mass, "lb").scale, 0.45359237);
  EXPECT_EQ(get(Quantity::Force, "lbf").scale, 4.4482216152605);
  // slug = lbf s^2 / ft = 4.4482216152605 / 0.3048 kg.
  EXPECT_LE(rel(get(Quantity::Mass, "slug").scale, 4.4482216152605 / 0.3048), 1e-15);
  // slug ft^2 = 1.3558179483 kg m^2 (printed to 11 figures: 1e-10 relative).
  EXPECT_LE(rel(get(Quantity::Inertia, "slug*ft2").scale, 1.3558179483), 1e-10);
  EXPECT_LE(rel(get(Quantity::Moment, "ft*lbf").scale, 1.3558179483), 1e-10);
  // Mechanical horsepower: 550 ft lbf / s = 745.69987158227022 W.
  EXPECT_LE(rel(get(Quantity::Power, "hp").scale, 550.0 * 0.3048 * 4.4482216152605), 1e-15);
  EXPECT_LE(rel(get(Quantity::Power, "hp").scale, 745.69987158227022), 1e-15);
  // psf, slug/ft^3, US gallon, inHg (conventional, at 0 degC: 3386.389 Pa).
  EXPECT_LE(rel(get(Quantity::Pressure, "lbf/ft2").scale, 4.4482216152605 / (0.3048 * 0.3048)), 1e-15);
  EXPECT_LE(rel(get(Quantity::Density, "slug/ft3").scale, 4.4482216152605 / 0.3048 / (0.3048 * 0.3048 * 0.3048)), 1e-15);
  EXPECT_LE(rel(get(Quantity::Volume, "gal").scale, 231.0 * 0.0254 * 0.0254 * 0.0254), 1e-15);
  EXPECT_LE(rel(get(Quantity::Pressure, "inHg").scale, 3386.389), 1e-7);
  EXPECT_LE(rel(get(Quantity::Stiffness, "lbf/ft").scale, 4.4482216152605 / 0.3048), 1e-15);
  EXPECT_EQ(get(Quantity::Dimensionless, "%").scale, 0.01);
}

// Temperatures are affine; temperature differences are not.
TEST(Units, Temperatures) {
  const UnitConversion c = get(Quantity::Temperature, "degC");
  const UnitConversion f = get(Quantity::Temperature, "degF");
  const UnitConversion r = get(Quantity::Temperature, "degR");
  EXPECT_NEAR(c.to_si(0.0), 273.15, 1e-12);
  EXPECT_NEAR(c.to_si(100.0), 373.15, 1e-12);
  EXPECT_NEAR(c.to_si(-273.15), 0.0, 1e-12);
  // Values of order 300 K: 1e-12 is a few ulp.
  EXPECT_NEAR(f.to_si(32.0), 273.15, 1e-12);
  EXPECT_NEAR(f.to_si(212.0), 373.15, 1e-12);
  EXPECT_NEAR(f.to_si(-40.0), c.to_si(-40.0), 1e-12);  // the two scales cross at -40
  EXPECT_NEAR(f.to_si(-459.67), 0.0, 1e-12);           // absolute zero
  EXPECT_NEAR(r.to_si(491.67), 273.15, 1e-12);
  // A temperature difference of 1 degC is 1 K, of 9 degF is 5 K, with no offset.
  EXPECT_EQ(get(Quantity::TemperatureDifference, "degC").to_si(15.0), 15.0);
  EXPECT_NEAR(get(Quantity::TemperatureDifference, "degF").to_si(9.0), 5.0, 1e-15);
  EXPECT_EQ(get(Quantity::TemperatureDifference, "degF").offset, 0.0);
}

TEST(Units, WrongQuantityIsRejected) {
  EXPECT_FALSE(find_unit(Quantity::Length, "kg").has_value());
  EXPECT_FALSE(find_unit(Quantity::Mass, "ft").has_value());
  EXPECT_FALSE(find_unit(Quantity::Angle, "m").has_value());
  EXPECT_FALSE(find_unit(Quantity::Velocity, "ft").has_value());
  EXPECT_FALSE(find_unit(Quantity::Force, "kg").has_value());
  EXPECT_FALSE(find_unit(Quantity::Inertia, "slug").has_value());
  EXPECT_FALSE(find_unit(Quantity::Moment, "N").has_value());
  EXPECT_FALSE(find_unit(Quantity::Power, "N*m").has_value());
  EXPECT_FALSE(find_unit(Quantity::Temperature, "Pa").has_value());
  // Unknown spellings and case matter.
  EXPECT_FALSE(find_unit(Quantity::Length, "feet").has_value());
  EXPECT_FALSE(find_unit(Quantity::Length, "M").has_value());
  EXPECT_FALSE(find_unit(Quantity::Length, " m").has_value());
  // Every unit of a quantity is rejected by every quantity it does not belong to, unless the
  // same spelling is legitimately shared (K, degC, degF, degR for temperature and difference).
  for (const auto& [q, si] : kSi) {
    for (const std::string& name : fdm::unit_names(q)) {
      for (const auto& [other, other_si] : kSi) {
        if (other == q) continue;
        const std::vector<std::string> names = fdm::unit_names(other);
        const bool shared = std::find(names.begin(), names.end(), name) != names.end();
        EXPECT_EQ(find_unit(other, name).has_value(), shared)
            << name << " as " << fdm::quantity_name(other);
      }
    }
  }
}

TEST(Units, UnitNamesForAllQuantities) {
  std::set<std::string> quantity_names;
  for (const auto& [q, si] : kSi) {
    SCOPED_TRACE(fdm::quantity_name(q));
    const std::vector<std::string> names = fdm::unit_names(q);
    ASSERT_FALSE(names.empty());
    // The SI unit is listed first, and every listed name is found, with a positive finite scale.
    EXPECT_EQ(names.front(), si);
    std::set<std::string> unique(names.begin(), names.end());
    EXPECT_EQ(unique.size(), names.size()) << "duplicate unit name";
    for (const std::string& n : names) {
      const UnitConversion c = get(q, n);
      EXPECT_TRUE(std::isfinite(c.scale) && c.scale > 0.0) << n;
    }
    quantity_names.insert(fdm::quantity_name(q));
  }
  EXPECT_EQ(quantity_names.size(), kSi.size());  // every quantity has its own name
}

}  // namespace
