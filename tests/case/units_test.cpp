#include "trackdyn/core/units.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <string>

#include "approx.hpp"

using namespace trackdyn::units;
using trackdyn::test::close;

namespace {
// A conversion is the decimal text parsed once, times an exact power of ten (or one more rounding
// for a non-decimal factor such as 3.6 or π/180): a few ulp at most.
constexpr double kConversionRel = 4e-16;

bool converts(const char* text, Dimension d, double si) {
  return close(parse_quantity(text, d), si, kConversionRel);
}

std::string message_of(const char* text, Dimension d) {
  try {
    parse_quantity(text, d);
  } catch (const UnitError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("units: every example of the brief converts to the hand-computed SI value",
          "[unit][units]") {
  CHECK(converts("300 km/h", kVelocity, 300.0 / 3.6));
  CHECK(converts("120 kN/mm", kStiffness, 120e6));
  CHECK(converts("1 mm", kLength, 1e-3));
  CHECK(converts("50 kNs/m", kDamping, 50e3));
  CHECK(converts("50 kN s/m", kDamping, 50e3));
  CHECK(converts("2.5 kHz", kFrequency, 2500.0));
  CHECK(converts("10 us", kTime, 1e-5));
  CHECK(converts("10 \xC2\xB5s", kTime, 1e-5));  // U+00B5 micro sign
  CHECK(converts("10 \xCE\xBCs", kTime, 1e-5));  // U+03BC Greek mu
  CHECK(converts("76.7 cm^2", kArea, 76.7e-4));
  CHECK(converts("3038 cm^4", kSecondMoment, 3038e-8));
  CHECK(converts("7850 kg/m^3", kDensity, 7850.0));
  CHECK(converts("210 GPa", kPressure, 210e9));
  CHECK(converts("40 t", kMass, 40e3));
  CHECK(converts("2.0e6 kg m^2", kInertia, 2.0e6));
  CHECK(converts("93.7 GN/m^1.5", kHertzConstant, 93.7e9));
  CHECK(converts("1.2 MN/m", kStiffness, 1.2e6));
  CHECK(converts("0 deg", kAngle, 0.0));
  CHECK(converts("180 deg", kAngle, 3.14159265358979323846));
  CHECK(converts("0.5 rad", kAngle, 0.5));
  CHECK(converts("15.8 GPa", kPressure, 15.8e9));
  CHECK(converts("1.184e-4 m^4", kSecondMoment, 1.184e-4));
  CHECK(converts("1.6e3 kg*m^2", kInertia, 1600.0));
  CHECK(converts("2 min", kTime, 120.0));
  CHECK(converts("1 h", kTime, 3600.0));
  CHECK(converts("3 ms", kTime, 3e-3));  // millisecond, not metre second
  CHECK(converts("5 nm", kLength, 5e-9));
  CHECK(converts("2 g", kMass, 2e-3));
  // A half power of a decimal prefix goes through std::pow (≤ 1 ulp) and one more product.
  constexpr double kHalfPowerRel = 1e-15;
  CHECK(close(parse_quantity("1 kN/mm^1.5", kHertzConstant), 1e3 / std::pow(1e-3, 1.5),
              kHalfPowerRel));
  CHECK(converts("   42 N/m  ", kStiffness, 42.0));
  CHECK(converts("-1e8 N/m", kStiffness, -1e8));  // ranges are the reader's business
  CHECK(converts("0.25", kDimensionless, 0.25));  // only dimensionless numbers may be bare
}

TEST_CASE("units: unit-only expressions have the right factor and dimension", "[unit][units]") {
  struct Row {
    const char* text;
    double factor;
    Dimension dim;
  };
  const Row rows[] = {{"m/s", 1.0, kVelocity},
                      {"N", 1.0, kForce},
                      {"kN", 1e3, kForce},
                      {"MNs/m", 1e6, kDamping},
                      {"kg*m^2", 1.0, kInertia},
                      {"N/m^1.5", 1.0, kHertzConstant},
                      {"km/h", 1.0 / 3.6, kVelocity},
                      {"Hz", 1.0, kFrequency},
                      {"N s/m", 1.0, kDamping},
                      {"deg", 3.14159265358979323846 / 180.0, kAngle},
                      {"kg m/s^2", 1.0, kForce},
                      {"s^-1", 1.0, kFrequency},
                      {"mm", 1e-3, kLength},
                      {"Ns/m", 1.0, kDamping}};
  for (const Row& r : rows) {
    INFO(r.text);
    const Unit u = parse_unit(r.text);
    CHECK(close(u.factor, r.factor, kConversionRel));
    CHECK(u.dimension == r.dim);
  }
}

TEST_CASE("units: the wrong dimension names the expected one", "[unit][units][input]") {
  CHECK(message_of("120 kN", kStiffness) == "expected a stiffness [N/m], got \"120 kN\" [N]");
  CHECK(message_of("3 mm", kDimensionless) == "expected a dimensionless number, got \"3 mm\" [m]");
  CHECK(message_of("10 deg", kDimensionless).find("expected a dimensionless number") !=
        std::string::npos);
  CHECK(message_of("1 Hz", kTime).find("[Hz]") != std::string::npos);
}

TEST_CASE("units: malformed text is rejected with a reason", "[unit][units][input]") {
  CHECK_THROWS_AS(parse_quantity("", kLength), UnitError);
  CHECK_THROWS_AS(parse_quantity("abc", kLength), UnitError);
  CHECK(message_of("5 furlong", kLength).find("unknown unit \"furlong\"") != std::string::npos);
  CHECK(message_of("5 kN/m/s", kDamping).find("more than one '/'") != std::string::npos);
  CHECK(message_of("5 m^x", kLength).find("bad power") != std::string::npos);
  CHECK(message_of("5 m^0.3", kLength).find("multiples of 1/2") != std::string::npos);
  CHECK(message_of("5 kN/", kForce).find("ends in") != std::string::npos);
  CHECK(message_of("5 /m", kForce).find("misplaced") != std::string::npos);
  CHECK_THROWS_AS(parse_quantity("1e999 m", kLength), UnitError);
  CHECK_THROWS_AS(parse_quantity("nan", kLength), UnitError);
  CHECK_THROWS_AS(parse_quantity("5 kt", kMass), UnitError);  // no prefix on the tonne
  CHECK_THROWS_AS(parse_quantity("5 kdeg", kAngle), UnitError);
}

TEST_CASE("units: format_quantity round-trips exactly and names the SI unit", "[unit][units]") {
  CHECK(format_quantity(0.001, kLength) == "0.001 m");
  CHECK(format_quantity(1.2e8, kStiffness) == "1.2e+08 N/m");
  CHECK(format_quantity(0.5, kDimensionless) == "0.5");
  CHECK(describe(kStiffness) == "a stiffness [N/m]");
  const Dimension dims[] = {kLength,
                            kVelocity,
                            kForce,
                            kStiffness,
                            kDamping,
                            kMass,
                            kInertia,
                            kPressure,
                            kDensity,
                            kArea,
                            kSecondMoment,
                            kTime,
                            kFrequency,
                            kAngle,
                            kHertzConstant,
                            kDimensionless,
                            Dimension{2, -3, -4, 0},
                            Dimension{0, 1, -2, 0}};
  const double values[] = {0.1, 1.0 / 3.0, 93.7e9, -2.5e-7, 6.02214076e23};
  for (const Dimension& d : dims)
    for (double v : values) {
      INFO(format_quantity(v, d));
      CHECK(parse_quantity(format_quantity(v, d), d) == v);  // exact: the symbol's factor is 1
    }
}

// Found by fuzzing (fuzz/fuzz_units.cpp, docs/fuzzing.md): a power with no symbol before it read
// the last element of an empty vector.
TEST_CASE("units: a power must follow a unit symbol", "[unit][units][input]") {
  CHECK(message_of("1200 kg ^2", kMass) ==
        "expected a mass [kg], got \"1200 kg ^2\": cannot read \"kg ^2\": '^' must follow a unit "
        "symbol");
  CHECK_THROWS_AS(parse_unit("^2"), UnitError);
  CHECK_THROWS_AS(parse_unit("m/^2"), UnitError);
}

// Found by fuzzing: exponents were summed in 8 bits, so sixteen "m^8" wrapped round to a plain
// number, and "t t t t t t t t t t" gave kg^30, which no unit text can name.
TEST_CASE("units: a unit's exponents are at most 8", "[unit][units][input]") {
  std::string wraps = "2";
  for (int k = 0; k < 16; ++k) wraps += " m^8";
  CHECK_THROWS_AS(parse_quantity(wraps, kDimensionless), UnitError);
  CHECK(message_of("1 m^8 m", kSecondMoment).find("exponents beyond 8") != std::string::npos);
  CHECK(message_of("1 m/tttttttth tt", kDimensionless).find("exponents beyond 8") !=
        std::string::npos);
  CHECK(parse_unit("m^8").dimension == Dimension{0, 16, 0, 0});
  CHECK(parse_unit("m^4 m^4").dimension == Dimension{0, 16, 0, 0});
}

// "^nan" passed both power checks (NaN compares false) and lround(NaN) gave the power 0, so
// "5 m^nan" read as the plain number 5.
TEST_CASE("units: a power that is not a number is rejected", "[unit][units][input]") {
  CHECK(message_of("5 m^nan", kDimensionless).find("multiples of 1/2 up to 8") != std::string::npos);
  CHECK_THROWS_AS(parse_unit("m^-nan"), UnitError);
  CHECK_THROWS_AS(parse_unit("m^inf"), UnitError);
}

// A juxtaposed symbol was split by trying every substring, so a long one took quadratic time
// (16 000 characters: 16 s, 20 000: 25 s); a piece is at most 5 bytes ("µrad"), so splitting is linear.
TEST_CASE("units: a long juxtaposed symbol is read in linear time", "[unit][units][input]") {
  const std::string long_unit = "1 " + std::string(20000, 'm');
  const auto start = std::chrono::steady_clock::now();
  CHECK(message_of(long_unit.c_str(), kLength).find("exponents beyond 8") != std::string::npos);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(seconds < 1.0);  // linear: under 1 ms
  CHECK(parse_unit("µradmin").factor == Approx(60e-6));  // the longest piece, then another
}
