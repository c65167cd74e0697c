#pragma once
// Physical quantities with units: the one parser every input path uses. Every dimensional quantity is a
// string with a unit; a plain number is accepted only for dimensionless quantities (docs/case-format.md).
// Units follow the SI brochure (BIPM, 9th ed., 2019): prefixes n u/µ m c k M G on the base symbols, a
// product written with a space, "*" or by juxtaposition ("kNs"), one solidus "/" after which every factor is in the denominator ("kN s/m" =
// kN·s/m, "kg/m^3"), and a power "^p" with p a multiple of 1/2.
#include <cstdint>
#include <string>
#include <string_view>

#include "trackdyn/core/error.hpp"

namespace trackdyn::units {

/// A physical dimension as exponents of kg, m, s (stored ×2, so N/m^1.5 is representable) and of
/// the plane angle (kept separate so that "deg" is accepted only where an angle is expected).
struct Dimension {
  std::int8_t mass2 = 0;    ///< 2 × exponent of kg
  std::int8_t length2 = 0;  ///< 2 × exponent of m
  std::int8_t time2 = 0;    ///< 2 × exponent of s
  std::int8_t angle = 0;    ///< exponent of rad (0 or 1 in practice)

  friend constexpr bool operator==(Dimension a, Dimension b) {
    return a.mass2 == b.mass2 && a.length2 == b.length2 && a.time2 == b.time2 && a.angle == b.angle;
  }
  friend constexpr bool operator!=(Dimension a, Dimension b) { return !(a == b); }
};

constexpr Dimension kDimensionless{0, 0, 0, 0};
constexpr Dimension kAngle{0, 0, 0, 1};
constexpr Dimension kMass{2, 0, 0, 0};
constexpr Dimension kLength{0, 2, 0, 0};
constexpr Dimension kTime{0, 0, 2, 0};
constexpr Dimension kFrequency{0, 0, -2, 0};
constexpr Dimension kVelocity{0, 2, -2, 0};
constexpr Dimension kAcceleration{0, 2, -4, 0};
constexpr Dimension kForce{2, 2, -4, 0};
constexpr Dimension kStiffness{2, 0, -4, 0};       ///< N/m
constexpr Dimension kDamping{2, 0, -2, 0};         ///< N s/m
constexpr Dimension kHertzConstant{2, -1, -4, 0};  ///< N/m^1.5
constexpr Dimension kInertia{2, 4, 0, 0};          ///< kg m^2
constexpr Dimension kPressure{2, -2, -4, 0};       ///< Pa
constexpr Dimension kDensity{2, -6, 0, 0};         ///< kg/m^3
constexpr Dimension kArea{0, 4, 0, 0};
constexpr Dimension kSecondMoment{0, 8, 0, 0};  ///< m^4

/// A unit: the factor that converts a value in it to SI, and its dimension.
struct Unit {
  double factor = 1.0;  ///< SI value of one of this unit, > 0
  Dimension dimension;
};

/// Raised for any malformed quantity or a quantity of the wrong dimension; the message is complete
/// and says what was expected, e.g.  expected a stiffness [N/m], got "120 kN" [N].
class UnitError : public Error {
 public:
  using Error::Error;
};

/// Parses a unit expression ("kN/mm", "kg m^2", "N/m^1.5", "km/h"). Throws UnitError.
Unit parse_unit(std::string_view text);

/// Parses "number unit" and returns the SI value. Throws UnitError when the text is malformed, when
/// the unit's dimension differs from `expected`, or when the unit is missing and `expected` is not
/// dimensionless (a plain "number" is accepted only for kDimensionless).
double parse_quantity(std::string_view text, Dimension expected);

/// The message for a number given without a unit where `d` needs one:
/// `100 has no unit; expected a velocity such as "100 km/h"`.
std::string no_unit_message(std::string_view number, Dimension d);

/// The SI symbol of a dimension: "N/m", "N s/m", "kg m^2", "m/s", "" for dimensionless, else "kg^a
/// m^b s^c".
std::string si_symbol(Dimension d);

/// A reader's name for a dimension with its SI symbol, "a stiffness [N/m]"; "a dimensionless
/// number" for none.
std::string describe(Dimension d);

/// Formats an SI value with the SI symbol, shortest round-trip digits: "0.001 m", "1.2e+08 N/m",
/// "0.5". parse_quantity(format_quantity(v, d), d) == v exactly.
std::string format_quantity(double si, Dimension d);

/// Shortest round-trip text of a double (std::to_chars), e.g. "-1e+08", "0.6".
std::string format_number(double v);

}  // namespace trackdyn::units
