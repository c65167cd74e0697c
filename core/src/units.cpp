#include "trackdyn/core/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace trackdyn::units {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A unit factor kept as mult × 10^(ten2/2) so that decimal prefixes combine exactly ("120 kN/mm" is
// 120 × 10^6 with a single rounding, not 120 × 1e3 / 1e-3).
struct Factor {
  double mult = 1.0;
  int ten2 = 0;  ///< 2 × exponent of ten
  Dimension dim;
};

struct Symbol {
  std::string_view name;
  double mult;  ///< non-decimal part of the SI value
  int ten;      ///< decimal exponent of the SI value
  Dimension dim;
  bool prefixable;
};

// SI brochure (BIPM 2019) Tables 2, 4 and 8; tonne, hour, minute and degree are the non-SI units
// accepted for use with the SI (Table 8). The gram carries ten = -3 so that "kg" is exactly 1 kg.
constexpr std::array<Symbol, 10> kSymbols{{
    {"m", 1.0, 0, kLength, true},
    {"g", 1.0, -3, kMass, true},
    {"s", 1.0, 0, kTime, true},
    {"N", 1.0, 0, kForce, true},
    {"Pa", 1.0, 0, kPressure, true},
    {"Hz", 1.0, 0, kFrequency, true},
    {"rad", 1.0, 0, kAngle, true},
    {"t", 1.0, 3, kMass, false},
    {"h", 3600.0, 0, kTime, false},
    {"min", 60.0, 0, kTime, false},
}};

struct Prefix {
  std::string_view text;
  int ten;
};
// "u", U+00B5 MICRO SIGN and U+03BC GREEK SMALL LETTER MU all mean micro.
constexpr std::array<Prefix, 9> kPrefixes{{{"n", -9},
                                           {"u", -6},
                                           {"\xC2\xB5", -6},
                                           {"\xCE\xBC", -6},
                                           {"m", -3},
                                           {"c", -2},
                                           {"k", 3},
                                           {"M", 6},
                                           {"G", 9}}};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail(std::string_view text, const std::string& why) {
  throw UnitError("cannot read \"" + std::string(text) + "\": " + why);
}

// One symbol with an optional prefix, e.g. "kN", "mm", "min", "deg"; nullopt when it is none.
std::optional<Factor> match_piece(std::string_view s) {
  if (s == "deg" || s == "\xC2\xB0") return Factor{kPi / 180.0, 0, kAngle};
  for (const Symbol& sym : kSymbols)
    if (s == sym.name) return Factor{sym.mult, 2 * sym.ten, sym.dim};
  for (const Prefix& p : kPrefixes) {
    if (s.size() <= p.text.size() || s.substr(0, p.text.size()) != p.text) continue;
    const std::string_view rest = s.substr(p.text.size());
    for (const Symbol& sym : kSymbols)
      if (sym.prefixable && rest == sym.name)
        return Factor{sym.mult, 2 * (sym.ten + p.ten), sym.dim};
  }
  return std::nullopt;
}

// The longest piece match_piece accepts, in bytes: a two-byte micro sign and "rad".
constexpr std::size_t kLongestPiece = 5;

// Splits a juxtaposed symbol ("kNs", "kgm") into the fewest pieces (so "mm" is millimetre, "ms"
// millisecond and "Ns" newton second): dynamic programming over the split points, each piece at
// most kLongestPiece bytes (linear in the length).
std::vector<Factor> split_symbol(std::string_view s, std::string_view whole) {
  const std::size_t n = s.size();
  constexpr int kNone = std::numeric_limits<int>::max();
  std::vector<int> best(n + 1, kNone);
  std::vector<std::size_t> from(n + 1, 0);
  best[0] = 0;
  for (std::size_t end = 1; end <= n; ++end)
    for (std::size_t begin = end > kLongestPiece ? end - kLongestPiece : 0; begin < end; ++begin)
      if (best[begin] != kNone && best[begin] + 1 < best[end] &&
          match_piece(s.substr(begin, end - begin))) {
        best[end] = best[begin] + 1;
        from[end] = begin;
      }
  if (best[n] == kNone) fail(whole, "unknown unit \"" + std::string(s) + "\"");
  std::vector<Factor> pieces;
  for (std::size_t end = n; end > 0; end = from[end])
    pieces.insert(pieces.begin(), *match_piece(s.substr(from[end], end - from[end])));
  return pieces;
}

std::int8_t scale_exponent(int e, int p2, std::string_view whole) {
  const int num = e * p2;
  if (num % 2 != 0) fail(whole, "the power gives a fractional exponent finer than 1/2");
  return static_cast<std::int8_t>(num / 2);
}

// f^(p2/2)
void raise(Factor& f, int p2, std::string_view whole) {
  f.mult = std::pow(f.mult, 0.5 * p2);
  const int ten4 = f.ten2 * p2;  // 4 × exponent of ten
  if (ten4 % 2 == 0) {
    f.ten2 = ten4 / 2;
  } else {
    f.mult *= std::pow(10.0, 0.25 * ten4);
    f.ten2 = 0;
  }
  f.dim.mass2 = scale_exponent(f.dim.mass2, p2, whole);
  f.dim.length2 = scale_exponent(f.dim.length2, p2, whole);
  f.dim.time2 = scale_exponent(f.dim.time2, p2, whole);
  if (f.dim.angle != 0 && p2 % 2 != 0) fail(whole, "half powers of an angle are not supported");
  f.dim.angle = static_cast<std::int8_t>(f.dim.angle * p2 / 2);
}

// Every exponent of the product stays within ±8, the range of "^p", so that si_symbol can name
// any unit read (and the 8-bit exponents cannot wrap).
std::int8_t add_exponent(int acc, int add, int limit, std::string_view whole) {
  const int e = acc + add;
  if (e > limit || e < -limit) fail(whole, "exponents beyond 8 are not supported");
  return static_cast<std::int8_t>(e);
}

void multiply(Factor& acc, const Factor& f, bool divide, std::string_view whole) {
  const int s = divide ? -1 : 1;
  acc.mult = divide ? acc.mult / f.mult : acc.mult * f.mult;
  acc.ten2 += s * f.ten2;
  acc.dim.mass2 = add_exponent(acc.dim.mass2, s * f.dim.mass2, 16, whole);
  acc.dim.length2 = add_exponent(acc.dim.length2, s * f.dim.length2, 16, whole);
  acc.dim.time2 = add_exponent(acc.dim.time2, s * f.dim.time2, 16, whole);
  acc.dim.angle = add_exponent(acc.dim.angle, s * f.dim.angle, 8, whole);
}

Factor parse_factor(std::string_view text) {
  const std::string_view whole = text;
  text = trim(text);
  if (text.empty()) fail(whole, "no unit");
  Factor acc;
  bool denominator = false;
  bool expect_term = true;  // a term must follow the start, "*" and "/"
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == ' ' || c == '\t') {
      ++i;
      continue;
    }
    if (c == '*' || c == '/') {
      if (expect_term) fail(whole, std::string("misplaced '") + c + "'");
      if (c == '/') {
        if (denominator)
          fail(whole, "more than one '/' (write every factor of the denominator after one '/')");
        denominator = true;
      }
      expect_term = true;
      ++i;
      continue;
    }
    std::size_t j = i;
    std::string_view token;
    // km/h is one symbol (SI brochure: the solidus would otherwise start a denominator).
    if (text.substr(i, 4) == "km/h" &&
        (i + 4 == text.size() || text[i + 4] == ' ' || text[i + 4] == '*' || text[i + 4] == '^')) {
      token = text.substr(i, 4);
      j = i + 4;
    } else {
      while (j < text.size() && text[j] != ' ' && text[j] != '\t' && text[j] != '*' &&
             text[j] != '/' && text[j] != '^')
        ++j;
      token = text.substr(i, j - i);
    }
    if (token.empty()) fail(whole, "'^' must follow a unit symbol");
    int p2 = 2;
    if (j < text.size() && text[j] == '^') {
      std::size_t k = j + 1;
      while (k < text.size() && text[k] != ' ' && text[k] != '\t' && text[k] != '*' &&
             text[k] != '/')
        ++k;
      const std::string_view ptext = text.substr(j + 1, k - j - 1);
      double p = 0.0;
      const char* first = ptext.data();
      const char* last = first + ptext.size();
      if (!ptext.empty() && *first == '+') ++first;
      const auto res = std::from_chars(first, last, p);
      if (ptext.empty() || res.ec != std::errc() || res.ptr != last)
        fail(whole, "bad power \"^" + std::string(ptext) + "\"");
      const double twice = 2.0 * p;
      if (!(std::abs(twice) <= 16) || std::abs(twice - std::round(twice)) > 1e-12)  // NaN fails
        fail(whole, "powers must be multiples of 1/2 up to 8");
      p2 = static_cast<int>(std::lround(twice));
      j = k;
    }
    std::vector<Factor> pieces;
    if (token == "km/h") {
      pieces.push_back(Factor{1.0 / 3.6, 0, kVelocity});
    } else {
      pieces = split_symbol(token, whole);
    }
    // A power binds to the last symbol of a juxtaposed group: "kNs^2" is kN·s².
    if (p2 != 2) raise(pieces.back(), p2, whole);
    for (const Factor& f : pieces) multiply(acc, f, denominator, whole);
    expect_term = false;
    i = j;
  }
  if (expect_term) fail(whole, "the unit ends in '*' or '/'");
  return acc;
}

// value × mult × 10^(ten2/2) with one rounding for the decimal part where the exponent is whole.
double apply(double value, const Factor& f) {
  double v = value * f.mult;
  if (f.ten2 % 2 != 0) return v * std::pow(10.0, 0.5 * f.ten2);
  const int e = f.ten2 / 2;
  double p = 1.0;
  for (int k = 0; k < std::abs(e); ++k) p *= 10.0;  // exact up to 1e22
  return e >= 0 ? v * p : v / p;
}

std::string exponent_text(int twice) {
  if (twice % 2 == 0) return std::to_string(twice / 2);
  return format_number(0.5 * twice);
}

}  // namespace

std::string format_number(double v) {
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

Unit parse_unit(std::string_view text) {
  const Factor f = parse_factor(text);
  return Unit{apply(1.0, f), f.dim};
}

double parse_quantity(std::string_view text, Dimension expected) {
  const std::string_view s = trim(text);
  if (s.empty()) throw UnitError("expected " + describe(expected) + ", got an empty string");
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (*first == '+') ++first;
  double value = 0.0;
  const auto res = std::from_chars(first, last, value);
  if (res.ec != std::errc() || !std::isfinite(value))
    throw UnitError("expected " + describe(expected) + ", got \"" + std::string(text) +
                    "\" (not a number with a unit)");
  const std::string_view unit_text =
      trim(std::string_view(res.ptr, static_cast<std::size_t>(last - res.ptr)));
  if (unit_text.empty()) {
    // Only dimensionless quantities may be written without a unit: a bare "100" for a speed is more often
    // meant as km/h than as m/s, so guessing SI would be silently wrong.
    if (expected == kDimensionless) return value;
    throw UnitError(no_unit_message(s, expected));
  }
  Factor f;
  try {
    f = parse_factor(unit_text);
  } catch (const UnitError& e) {
    throw UnitError("expected " + describe(expected) + ", got \"" + std::string(text) +
                    "\": " + e.what());
  }
  if (f.dim != expected)
    throw UnitError("expected " + describe(expected) + ", got \"" + std::string(text) + "\" [" +
                    (f.dim == kDimensionless ? std::string("dimensionless") : si_symbol(f.dim)) +
                    "]");
  const double si = apply(value, f);
  if (!std::isfinite(si)) throw UnitError("\"" + std::string(text) + "\" overflows");
  return si;
}

namespace {
struct Named {
  Dimension dim;
  std::string_view symbol;
  std::string_view name;
  std::string_view example;  ///< the unit a railway engineer would write, for "such as" hints
};
constexpr std::array<Named, 17> kNamed{{
    {kDimensionless, "", "a dimensionless number", ""},
    {kAngle, "rad", "an angle", "deg"},
    {kMass, "kg", "a mass", "t"},
    {kLength, "m", "a length", "m"},
    {kTime, "s", "a time", "s"},
    {kFrequency, "Hz", "a frequency", "Hz"},
    {kVelocity, "m/s", "a velocity", "km/h"},
    {kAcceleration, "m/s^2", "an acceleration", "m/s^2"},
    {kForce, "N", "a force", "kN"},
    {kStiffness, "N/m", "a stiffness", "kN/mm"},
    {kDamping, "N s/m", "a damping", "kNs/m"},
    {kHertzConstant, "N/m^1.5", "a Hertz constant", "N/m^1.5"},
    {kInertia, "kg m^2", "a moment of inertia", "kg m^2"},
    {kPressure, "Pa", "a pressure", "GPa"},
    {kDensity, "kg/m^3", "a density", "kg/m^3"},
    {kArea, "m^2", "an area", "m^2"},
    {kSecondMoment, "m^4", "a second moment of area", "m^4"},
}};

const Named* named(Dimension d) {
  for (const Named& n : kNamed)
    if (n.dim == d) return &n;
  return nullptr;
}
}  // namespace

std::string si_symbol(Dimension d) {
  if (const Named* n = named(d)) return std::string(n->symbol);
  std::string out;
  auto add = [&out](std::string_view sym, int twice) {
    if (twice == 0) return;
    if (!out.empty()) out += ' ';
    out += sym;
    if (twice != 2) out += "^" + exponent_text(twice);
  };
  add("kg", d.mass2);
  add("m", d.length2);
  add("s", d.time2);
  add("rad", 2 * d.angle);
  return out;
}

std::string describe(Dimension d) {
  if (const Named* n = named(d))
    return d == kDimensionless ? std::string(n->name)
                               : std::string(n->name) + " [" + std::string(n->symbol) + "]";
  return "a quantity [" + si_symbol(d) + "]";
}

std::string no_unit_message(std::string_view number, Dimension d) {
  const Named* n = named(d);
  const std::string unit = n ? std::string(n->example) : si_symbol(d);
  const std::string what = n ? std::string(n->name) : "a quantity [" + si_symbol(d) + "]";
  std::string m = std::string(number) + " has no unit; expected " + what + " such as \"" + std::string(number) +
                  " " + unit + "\"";
  if (n && n->example != n->symbol) m += " or \"" + std::string(number) + " " + std::string(n->symbol) + "\"";
  return m;
}

std::string format_quantity(double si, Dimension d) {
  const std::string symbol = si_symbol(d);
  return symbol.empty() ? format_number(si) : format_number(si) + " " + symbol;
}

}  // namespace trackdyn::units
