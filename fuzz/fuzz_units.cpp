// libFuzzer harness for the unit parser (core/src/units.cpp): parse_unit and parse_quantity on any
// text. Input: byte 0 picks the expected dimension, the rest is the quantity text. Besides the
// sanitizers it checks two contracts of units.hpp: format_quantity round-trips exactly, and the SI
// symbol of any accepted unit reads back as that unit's dimension with factor 1.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <string_view>

#include "trackdyn/core/units.hpp"

namespace u = trackdyn::units;

namespace {

constexpr u::Dimension kDimensions[] = {
    u::kDimensionless, u::kAngle,     u::kMass,          u::kLength,   u::kTime,
    u::kFrequency,     u::kVelocity,  u::kAcceleration,  u::kForce,    u::kStiffness,
    u::kDamping,       u::kHertzConstant, u::kInertia,   u::kPressure, u::kDensity,
    u::kArea,          u::kSecondMoment};

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "contract broken: %s\n", what.c_str());
  std::abort();
}

void check_round_trip(double si, u::Dimension d) {
  const std::string text = u::format_quantity(si, d);
  double back = 0.0;
  try {
    back = u::parse_quantity(text, d);
  } catch (const u::UnitError& e) {
    broken("format_quantity gave \"" + text + "\", which does not read back: " + e.what());
  }
  if (back != si) broken("\"" + text + "\" reads back as " + u::format_number(back));
}

void check_symbol(const u::Unit& unit) {
  const std::string symbol = u::si_symbol(unit.dimension);
  if (symbol.empty()) return;  // dimensionless: there is no symbol to read
  try {
    const u::Unit si = u::parse_unit(symbol);
    if (si.dimension != unit.dimension || si.factor != 1.0)
      broken("the SI symbol \"" + symbol + "\" reads as another unit");
  } catch (const u::UnitError& e) {
    broken("the SI symbol \"" + symbol + "\" does not read: " + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const u::Dimension expected = kDimensions[data[0] % std::size(kDimensions)];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    check_symbol(u::parse_unit(text));
  } catch (const u::UnitError&) {
  }
  try {
    check_round_trip(u::parse_quantity(text, expected), expected);
  } catch (const u::UnitError&) {
  }
  // The same text against the dimension of its own unit part, so that most units reach the end.
  const std::size_t space = text.find(' ');
  if (space != std::string::npos) {
    try {
      const u::Unit unit = u::parse_unit(std::string_view(text).substr(space + 1));
      check_round_trip(u::parse_quantity(text, unit.dimension), unit.dimension);
    } catch (const u::UnitError&) {
    }
  }
  return 0;
}
