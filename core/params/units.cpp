#include "crackle/units.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "crackle/params.hpp"  // didYouMean
#include "units_detail.hpp"

namespace crackle {

Dimension Dimension::operator*(const Dimension& o) const {
  return {static_cast<std::int8_t>(length + o.length), static_cast<std::int8_t>(mass + o.mass),
          static_cast<std::int8_t>(time + o.time), static_cast<std::int8_t>(angle + o.angle)};
}

Dimension Dimension::operator/(const Dimension& o) const {
  return {static_cast<std::int8_t>(length - o.length), static_cast<std::int8_t>(mass - o.mass),
          static_cast<std::int8_t>(time - o.time), static_cast<std::int8_t>(angle - o.angle)};
}

Dimension Dimension::pow(int n) const {
  return {static_cast<std::int8_t>(length * n), static_cast<std::int8_t>(mass * n), static_cast<std::int8_t>(time * n),
          static_cast<std::int8_t>(angle * n)};
}

std::string Dimension::str() const {
  // SI's customary order: mass, length, time (as in "kg m^-1 s^-2"), then angle.
  const std::array<std::pair<const char*, int>, 4> parts{{{"kg", mass}, {"m", length}, {"s", time}, {"rad", angle}}};
  std::string s;
  for (const auto& [symbol, exponent] : parts) {
    if (exponent == 0) continue;
    if (!s.empty()) s += ' ';
    s += symbol;
    if (exponent != 1) {
      s += '^';
      s += std::to_string(exponent);
    }
  }
  return s.empty() ? "dimensionless" : s;
}

namespace {

constexpr Dimension kLength{1, 0, 0, 0};
constexpr Dimension kMass{0, 1, 0, 0};
constexpr Dimension kTime{0, 0, 1, 0};
constexpr Dimension kAngle{0, 0, 0, 1};
constexpr Dimension kPressure{-1, 1, -2, 0};
constexpr Dimension kForce{1, 1, -2, 0};
constexpr Dimension kEnergy{2, 1, -2, 0};
constexpr Dimension kPower{2, 1, -3, 0};
constexpr Dimension kFrequency{0, 0, -1, 0};
constexpr Dimension kVolume{3, 0, 0, 0};
constexpr Dimension kViscosity{-1, 1, -1, 0};

// A factor to SI kept as scale * 10^decade, so that prefixes multiply exactly.
struct Scaled {
  double scale = 1.0;
  int decade = 0;
  Dimension dim;
};

struct Symbol {
  std::string_view name;
  double scale;
  int decade;
  Dimension dim;
  bool prefixable;
};

// 1 lbf/in^2 = 0.45359237 kg * 9.80665 m/s^2 / (0.0254 m)^2, exact by definition.
constexpr double kPsi = 0.45359237 * 9.80665 / (0.0254 * 0.0254);

// Whole symbols are matched before prefixes, so "min" is a minute and "m" a metre.
constexpr std::array<Symbol, 19> kSymbols{{
    {"m", 1.0, 0, kLength, true},
    {"g", 1.0, -3, kMass, true},
    {"s", 1.0, 0, kTime, true},
    {"Pa", 1.0, 0, kPressure, true},
    {"N", 1.0, 0, kForce, true},
    {"J", 1.0, 0, kEnergy, true},
    {"W", 1.0, 0, kPower, true},
    {"Hz", 1.0, 0, kFrequency, true},
    {"L", 1.0, -3, kVolume, true},
    {"bar", 1.0, 5, kPressure, true},
    {"rad", 1.0, 0, kAngle, false},
    {"deg", std::numbers::pi / 180.0, 0, kAngle, false},
    {"\xC2\xB0", std::numbers::pi / 180.0, 0, kAngle, false},  // the degree sign
    {"min", 60.0, 0, kTime, false},
    {"h", 3600.0, 0, kTime, false},
    {"day", 86400.0, 0, kTime, false},
    {"psi", kPsi, 0, kPressure, false},
    {"ksi", kPsi, 3, kPressure, false},
    {"cP", 1.0, -3, kViscosity, false},  // centipoise, the usual unit of a fluid's viscosity
}};

struct Prefix {
  std::string_view name;
  int decade;
};

constexpr std::array<Prefix, 10> kPrefixes{{
    {"n", -9},
    {"u", -6},
    {"\xC2\xB5", -6},  // micro sign
    {"\xCE\xBC", -6},  // Greek mu
    {"m", -3},
    {"c", -2},
    {"k", 3},
    {"M", 6},
    {"G", 9},
    {"T", 12},
}};

double pow10(int n) {
  static constexpr std::array<double, 23> exact{1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                                1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  if (n >= 0 && n < static_cast<int>(exact.size())) return exact[static_cast<std::size_t>(n)];
  return std::pow(10.0, n);
}

// x * 10^decade with one rounding where 10^|decade| is exact (dividing keeps 1e-3 exact too).
double applyDecade(double x, int decade) { return decade >= 0 ? x * pow10(decade) : x / pow10(-decade); }

std::vector<std::string> knownSymbols() {
  std::vector<std::string> all;
  for (const Symbol& s : kSymbols)
    if (static_cast<unsigned char>(s.name[0]) < 0x80) all.emplace_back(s.name);
  for (const Symbol& s : kSymbols) {
    if (!s.prefixable) continue;
    for (const Prefix& p : kPrefixes)
      if (static_cast<unsigned char>(p.name[0]) < 0x80) all.push_back(std::string(p.name) + std::string(s.name));
  }
  return all;
}

// Case slips ("Mpa", "gpa") are the common mistake: prefer a symbol equal but for case.
std::string suggestSymbol(std::string_view word) {
  const std::vector<std::string> all = knownSymbols();
  std::string best;
  int best_diff = 1 << 30;
  for (const std::string& candidate : all) {
    if (!detail::equalIgnoringCase(candidate, word)) continue;
    int diff = 0;
    for (std::size_t i = 0; i < word.size(); ++i) diff += candidate[i] != word[i];
    if (diff < best_diff) best = candidate, best_diff = diff;
  }
  return best.empty() ? didYouMean(std::string(word), all) : best;
}

std::string quoted(std::string_view s) {
  std::string q(1, '\'');  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "'" + s
  q += s;
  q += '\'';
  return q;
}

[[noreturn]] void fail(const std::string& what, std::string_view context) {
  throw std::invalid_argument(what + " in " + quoted(context));
}

bool findSymbol(std::string_view name, Scaled& out) {
  for (const Symbol& s : kSymbols)
    if (s.name == name) {
      out = {s.scale, s.decade, s.dim};
      return true;
    }
  for (const Prefix& p : kPrefixes) {
    if (!name.starts_with(p.name) || name.size() == p.name.size()) continue;
    const std::string_view rest = name.substr(p.name.size());
    for (const Symbol& s : kSymbols)
      if (s.prefixable && s.name == rest) {
        out = {s.scale, s.decade + p.decade, s.dim};
        return true;
      }
  }
  return false;
}

bool isSymbolByte(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || u >= 0x80;
}

// A unit's exponents, like each one written, stay within +-20: Dimension holds them in 8 bits,
// and a sum that wrapped round would silently be another dimension (m^255 is m^-1).
constexpr int kMaxExponent = 20;

// Reads "^n", "^-n", "^(-n)", "²" or "³" at text[i]; returns 1 when there is no exponent.
int readExponent(std::string_view text, std::size_t& i, std::string_view context) {
  if (text.substr(i).starts_with("\xC2\xB2")) return i += 2, 2;
  if (text.substr(i).starts_with("\xC2\xB3")) return i += 2, 3;
  if (i >= text.size() || text[i] != '^') return 1;
  ++i;
  const bool paren = i < text.size() && text[i] == '(';
  if (paren) ++i;
  if (i < text.size() && text[i] == '+') ++i;
  int n = 0;
  const auto [end, ec] = std::from_chars(text.data() + i, text.data() + text.size(), n);
  if (ec != std::errc{} || n < -kMaxExponent || n > kMaxExponent)
    fail("expected an integer exponent after '^'", context);
  i = static_cast<std::size_t>(end - text.data());
  if (paren) {
    if (i >= text.size() || text[i] != ')') fail("missing ')' after the exponent", context);
    ++i;
  }
  return n;
}

// total * factor^exponent; refused when one of its exponents leaves +-20.
Dimension raised(const Dimension& total, const Dimension& factor, int exponent, std::string_view context) {
  const auto add = [&](int sum, int part) {
    const int r = sum + part * exponent;
    if (r < -kMaxExponent || r > kMaxExponent) fail("an exponent of the unit beyond +-20", context);
    return static_cast<std::int8_t>(r);
  };
  return {add(total.length, factor.length), add(total.mass, factor.mass), add(total.time, factor.time),
          add(total.angle, factor.angle)};
}

// Left to right: "a/b c" is (a/b)*c, "kg/m/s" is kg m^-1 s^-1.
Scaled parseScaled(std::string_view text, std::string_view context) {
  Scaled total;
  std::size_t i = 0;
  bool have_factor = false;  // a factor since the last operator
  bool dividing = false;
  bool pending_operator = false;  // '*' or '/' read, factor expected
  while (i < text.size()) {
    const char c = text[i];
    if (c == ' ' || c == '\t') {
      ++i;
      continue;
    }
    if (c == '*' || c == '.' || c == '/' || text.substr(i).starts_with("\xC2\xB7")) {
      if (!have_factor) fail("missing unit before " + quoted(text.substr(i, 1)), context);
      dividing = c == '/';
      pending_operator = true;
      have_factor = false;
      i += (c == '\xC2') ? 2 : 1;
      continue;
    }
    Scaled factor;
    std::string_view name;
    if (c == '1') {
      name = text.substr(i, 1);
      ++i;
    } else if (isSymbolByte(c)) {
      const std::size_t start = i;
      // The superscripts are symbol-like bytes: stop before them.
      while (i < text.size() && isSymbolByte(text[i]) && !text.substr(i).starts_with("\xC2\xB2") &&
             !text.substr(i).starts_with("\xC2\xB3") && !text.substr(i).starts_with("\xC2\xB7"))
        ++i;
      name = text.substr(start, i - start);
      if (!findSymbol(name, factor)) {
        std::string what = "unknown unit " + quoted(name);
        if (context != name) what += " in " + quoted(context);
        const std::string suggestion = suggestSymbol(name);
        if (!suggestion.empty()) what += " (did you mean " + quoted(suggestion) + "?)";
        throw std::invalid_argument(what);
      }
    } else {
      fail("unexpected character " + quoted(text.substr(i, 1)), context);
    }
    if (have_factor && !pending_operator && name == "1") fail("unexpected '1'", context);
    int exponent = readExponent(text, i, context);
    if (dividing) exponent = -exponent;
    total.scale *= std::pow(factor.scale, exponent);
    total.decade += factor.decade * exponent;
    // Far beyond any double (1e308) whatever the scale; also keeps the int from overflowing.
    if (total.decade < -10000 || total.decade > 10000) fail("unit factor out of range", context);
    total.dim = raised(total.dim, factor.dim, exponent, context);
    have_factor = true;
    pending_operator = false;
    dividing = false;
  }
  if (pending_operator) fail("missing unit after the last operator", context);
  return total;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

namespace detail {
bool equalIgnoringCase(std::string_view a, std::string_view b) {
  const auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [&](char x, char y) { return lower(x) == lower(y); });
}
}  // namespace detail

Unit parseUnit(std::string_view text) {
  const std::string_view unit = trimmed(text);
  const Scaled s = parseScaled(unit, unit);
  const double to_si = applyDecade(s.scale, s.decade);
  // "Tm^20 Tm^20/m^40" is 1e480: as inf (or 0) it would turn every value into inf (or 0).
  if (!std::isfinite(to_si) || to_si == 0.0) fail("unit factor out of range", unit);
  return {to_si, s.dim};
}

namespace detail {

QuantityParts splitQuantity(std::string_view text) {
  const std::string_view all = trimmed(text);
  std::string_view rest = all;
  const bool plus = rest.starts_with('+');
  if (plus) rest.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), value);
  if (ec == std::errc::result_out_of_range) throw std::invalid_argument("number out of range in " + quoted(all));
  if (ec != std::errc{} || (plus && rest.starts_with('-')))
    throw std::invalid_argument("expected a number, optionally with a unit, got " + quoted(all));
  if (!std::isfinite(value)) throw std::invalid_argument("expected a finite number, got " + quoted(all));
  return {value, trimmed(rest.substr(static_cast<std::size_t>(end - rest.data())))};
}

Quantity convert(double number, std::string_view unit, std::string_view context) {
  if (unit.empty()) return {number, {}, false};
  const Scaled s = parseScaled(unit, context);
  const double value = applyDecade(number * s.scale, s.decade);
  // "1e300 GPa" overflows in SI as "1e400" does when written: out of range, not inf (nor 0).
  if (!std::isfinite(value) || (value == 0.0 && number != 0.0))
    throw std::invalid_argument("number out of range in " + quoted(context));
  return {value, s.dim, true};
}

std::string_view dimensionName(const Dimension& dim) {
  struct Named {
    Dimension dim;
    std::string_view name;
  };
  static constexpr std::array<Named, 21> kNamed{{
      {{}, "a dimensionless number"},
      {kLength, "a length"},
      {kMass, "a mass"},
      {kTime, "a time"},
      {kAngle, "an angle"},
      {{2, 0, 0, 0}, "an area"},
      {kVolume, "a volume"},
      {kFrequency, "a frequency"},
      {{1, 0, -1, 0}, "a velocity"},
      {{1, 0, -2, 0}, "an acceleration"},
      {{0, 0, -1, 1}, "an angular velocity"},
      {kForce, "a force"},
      {kPressure, "a pressure"},
      {{-2, 1, -2, 0}, "a pressure gradient"},
      {kEnergy, "an energy"},
      {kPower, "a power"},
      {{-3, 1, 0, 0}, "a density"},
      {kViscosity, "a viscosity"},
      {{3, 0, -1, 0}, "a flow rate"},
      {{2, 0, -1, 0}, "a diffusivity"},
      {{0, 1, -2, 0}, "an energy per area"},
  }};
  for (const Named& n : kNamed)
    if (n.dim == dim) return n.name;
  return {};
}

}  // namespace detail

Quantity parseQuantity(std::string_view text) {
  const std::string_view all = trimmed(text);
  const detail::QuantityParts parts = detail::splitQuantity(all);
  return detail::convert(parts.number, parts.unit, all);
}

}  // namespace crackle
