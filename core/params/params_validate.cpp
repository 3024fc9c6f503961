// validate(): checks the user's YAML block against a spec, key by key, collecting every error.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "crackle/params.hpp"
#include "crackle/units.hpp"
#include "params_detail.hpp"
#include "units_detail.hpp"

namespace crackle {

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string describeNode(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "no value";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a block of keys";
  return quoted(node.Scalar());
}

std::string duplicateKeyMessage(const std::string& key, const std::string& path, const Place& first) {
  return "duplicate key " + quoted(key) + (path.empty() ? "" : " in " + path) + " (first given at " + first.str() + ")";
}

// Bounds are in the declared unit; NaN is out of any range.
bool outOfRange(const ParamDecl& d, double x) {
  const bool low = d.min && (d.min_exclusive ? !(x > *d.min) : !(x >= *d.min));
  const bool high = d.max && (d.max_exclusive ? !(x < *d.max) : !(x <= *d.max));
  return low || high;
}

// A number as read in the declared unit, and in SI.
struct Number {
  double declared = 0.0;
  double si = 0.0;
};

class Validator {
 public:
  Validator(std::string file, Diagnostics& diags) : file_(std::move(file)), diags_(diags) {}

  Params block(const ParamSpec& spec, const YAML::Node& node, const std::string& path, Place where) const;

 private:
  // A node without a mark (made, not read) is placed at `fallback`; one from a --set at the option.
  Place at(const YAML::Node& node, const Place& fallback) const {
    Place p = placeOf(node, file_);
    return p.line > 0 || p.file != file_ ? p : fallback;
  }
  void error(const Place& place, std::string message) const { diags_.error(place, std::move(message)); }

  Params::Value defaultValue(const ParamDecl& d, const std::string& qualified, const Place& where) const;
  // Reads a given value; false (with the errors reported) when it could not be read.
  bool read(const ParamDecl& d, const YAML::Node& node, const std::string& qualified, const Place& place,
            Params::Value& out) const;
  std::optional<Number> readNumber(const ParamDecl& d, const std::string& text, const std::string& qualified,
                                   const Place& place) const;
  std::optional<long> readInteger(const ParamDecl& d, const YAML::Node& node, const std::string& qualified,
                                  const Place& place) const;
  bool inRange(const ParamDecl& d, const Number& n, const std::string& text, const std::string& qualified,
               const Place& place) const;
  bool readRealList(const ParamDecl& d, const YAML::Node& node, const std::string& qualified, const Place& place,
                    std::vector<double>& out) const;

  std::string file_;
  Diagnostics& diags_;
};

Params::Value Validator::defaultValue(const ParamDecl& d, const std::string& qualified, const Place& where) const {
  Params::Value v;  // the default, in SI; monostate when there is none
  v.place = where;
  switch (d.type) {
    case ParamType::Real:
      if (const double* x = std::get_if<double>(&d.default_value)) {
        if (outOfRange(d, *x)) throw std::logic_error("the default of '" + qualified + "' is out of its own range");
        v.v = detail::convert(*x, d.unit, d.unit).value;
      }
      break;
    case ParamType::RealList:
      if (const auto* xs = std::get_if<std::vector<double>>(&d.default_value)) {
        std::vector<double> si;
        for (double x : *xs) si.push_back(detail::convert(x, d.unit, d.unit).value);
        v.v = std::move(si);
      }
      break;
    case ParamType::Block:
      if (detail::blockAlwaysPresent(d)) v.v = std::make_shared<Params>(block(*d.sub, YAML::Node(), qualified, where));
      break;
    case ParamType::BlockList: v.v = std::vector<Params>{}; break;
    default:  // the other types are stored as declared; none when there is no default
      std::visit([&v](const auto& x) { v.v = x; }, d.default_value);
  }
  return v;
}

bool Validator::inRange(const ParamDecl& d, const Number& n, const std::string& text, const std::string& qualified,
                        const Place& place) const {
  const double x = n.declared;
  if (!outOfRange(d, x)) return true;
  std::string written = quoted(qualified) + " = " + text;
  const std::string unit_suffix = d.unit.empty() ? "" : " " + d.unit;
  if (text != detail::formatNumber(x) && text != detail::formatNumber(x) + unit_suffix)
    written += " (" + detail::formatNumber(x) + unit_suffix + ")";
  if (d.min && d.max) error(place, written + " is out of range " + d.rangeText() + unit_suffix);
  else error(place, written + " is out of range: must be " + d.rangeText() + unit_suffix);
  return false;
}

std::optional<Number> Validator::readNumber(const ParamDecl& d, const std::string& text, const std::string& qualified,
                                            const Place& place) const {
  try {
    const detail::QuantityParts parts = detail::splitQuantity(text);
    Number n;
    // A bare number, or one in the declared unit itself, is taken exactly as written.
    if (parts.unit.empty() || parts.unit == d.unit) {
      n.declared = parts.number;
      n.si = detail::convert(parts.number, d.unit, d.unit).value;
    } else {
      const Quantity q = detail::convert(parts.number, parts.unit, text);
      const Unit declared = parseUnit(d.unit);
      if (!(q.dim == declared.dim)) {
        const std::string_view name = detail::dimensionName(declared.dim);
        std::string expects = name.empty() ? declared.dim.str() : std::string(name);
        if (!(declared.dim == Dimension{}))
          expects += name.empty() ? " (e.g. " + d.unit + ")" : " (" + declared.dim.str() + ", e.g. " + d.unit + ")";
        error(place, quoted(qualified) + " expects " + expects + ", got " + quoted(text));
        return std::nullopt;
      }
      n.si = q.value;
      n.declared = q.value / declared.to_si;
    }
    if (!inRange(d, n, text, qualified, place)) return std::nullopt;
    return n;
  } catch (const std::invalid_argument& e) {
    error(place, quoted(qualified) + ": " + e.what());
    return std::nullopt;
  }
}

std::optional<long> Validator::readInteger(const ParamDecl& d, const YAML::Node& node, const std::string& qualified,
                                           const Place& place) const {
  if (!node.IsScalar()) {
    error(place, quoted(qualified) + " expects an integer, got " + describeNode(node));
    return std::nullopt;
  }
  const std::string& text = node.Scalar();
  const char* first = text.data();
  const char* last = first + text.size();
  long value = 0;
  if (auto [end, ec] = std::from_chars(first, last, value); ec != std::errc{} || end != last) {
    // "1e4" is an integer too, when it is one.
    double x = 0.0;
    const auto [dend, dec] = std::from_chars(first, last, x);
    constexpr double kLimit = 9.2e18;  // inside the range of long
    if (dec != std::errc{} || dend != last || !(std::abs(x) < kLimit) || x != std::floor(x)) {
      error(place, quoted(qualified) + " expects an integer, got " + quoted(text));
      return std::nullopt;
    }
    value = static_cast<long>(x);
  }
  const auto declared = static_cast<double>(value);
  if (!inRange(d, {declared, declared}, text, qualified, place)) return std::nullopt;
  return value;
}

// A YAML list of numbers ("[0, 5 m]"), or the text "[0, 5] m" whose unit applies to each.
bool Validator::readRealList(const ParamDecl& d, const YAML::Node& node, const std::string& qualified,
                             const Place& place, std::vector<double>& out) const {
  std::vector<std::pair<std::string, Place>> items;
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node item = node[i];
      const Place item_place = at(item, place);
      if (d.pairs && item.IsSequence() && item.size() == 2 && item[0].IsScalar() && item[1].IsScalar()) {
        for (std::size_t k = 0; k < 2; ++k) items.emplace_back(item[k].Scalar(), at(item[k], item_place));
        continue;
      }
      if (!item.IsScalar()) {
        error(item_place, quoted(qualified + "[" + std::to_string(i) + "]") +
                              (d.pairs ? " expects an [x, y] point, got " : " expects a number, got ") +
                              describeNode(item));
        return false;
      }
      items.emplace_back(item.Scalar(), item_place);
    }
  } else if (node.IsScalar() && node.Scalar().starts_with('[') && node.Scalar().find(']') != std::string::npos) {
    const std::string& text = node.Scalar();
    const std::size_t close = text.find(']');
    const std::string unit = text.substr(close + 1);
    const std::string inner = text.substr(1, close - 1);
    if (inner.find_first_not_of(" \t") != std::string::npos) {
      for (std::size_t start = 0;;) {
        const std::size_t comma = std::min(inner.find(',', start), inner.size());
        items.emplace_back(inner.substr(start, comma - start) + unit, place);
        if (comma == inner.size()) break;
        start = comma + 1;
      }
    }
  } else {
    error(place, quoted(qualified) + " expects a list of numbers, got " + describeNode(node));
    return false;
  }
  if (d.list_size >= 0 && items.size() != static_cast<std::size_t>(d.list_size)) {
    error(place, quoted(qualified) + " expects " + std::to_string(d.list_size) + " values, got " +
                     std::to_string(items.size()));
    return false;
  }
  bool ok = true;
  out.clear();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto n = readNumber(d, items[i].first, qualified + "[" + std::to_string(i) + "]", items[i].second);
    ok = ok && n.has_value();
    if (n) out.push_back(n->si);
  }
  return ok;
}

bool Validator::read(const ParamDecl& d, const YAML::Node& node, const std::string& qualified, const Place& place,
                     Params::Value& out) const {
  const auto needScalar = [&](const char* what) {
    if (node.IsScalar()) return true;
    error(place, quoted(qualified) + " expects " + what + ", got " + describeNode(node));
    return false;
  };
  switch (d.type) {
    case ParamType::Real: {
      if (!needScalar("a number with an optional unit")) return false;
      const auto n = readNumber(d, node.Scalar(), qualified, place);
      if (n) out.v = n->si;
      return n.has_value();
    }
    case ParamType::Integer: {
      const auto n = readInteger(d, node, qualified, place);
      if (n) out.v = *n;
      return n.has_value();
    }
    case ParamType::Boolean: {
      if (!needScalar("true or false")) return false;
      const std::string& s = node.Scalar();
      if (detail::equalIgnoringCase(s, "true") || detail::equalIgnoringCase(s, "yes")) {
        out.v = true;
      } else if (detail::equalIgnoringCase(s, "false") || detail::equalIgnoringCase(s, "no")) {
        out.v = false;
      } else {
        error(place, quoted(qualified) + " expects true or false, got " + quoted(s));
        return false;
      }
      return true;
    }
    case ParamType::String:
      if (!needScalar("a string")) return false;
      out.v = node.Scalar();
      return true;
    case ParamType::Choice: {
      if (!needScalar("one of its choices")) return false;
      const std::string& s = node.Scalar();
      if (std::find(d.choices.begin(), d.choices.end(), s) == d.choices.end()) {
        std::string list;
        for (const std::string& c : d.choices) list += (list.empty() ? "" : ", ") + c;
        std::string message = quoted(qualified) + " must be one of " + list + "; got " + quoted(s);
        const std::string near = didYouMean(s, d.choices);
        if (!near.empty()) message += " (did you mean " + quoted(near) + "?)";
        error(place, message);
        return false;
      }
      out.v = s;
      return true;
    }
    case ParamType::RealList: {
      std::vector<double> values;
      if (!readRealList(d, node, qualified, place, values)) return false;
      out.v = std::move(values);
      return true;
    }
    case ParamType::StringList: {
      if (!node.IsSequence()) {
        error(place, quoted(qualified) + " expects a list of words, got " + describeNode(node));
        return false;
      }
      std::vector<std::string> words;
      for (std::size_t i = 0; i < node.size(); ++i) {
        if (!node[i].IsScalar()) {
          error(at(node[i], place),
                quoted(qualified + "[" + std::to_string(i) + "]") + " expects a word, got " + describeNode(node[i]));
          return false;
        }
        words.push_back(node[i].Scalar());
      }
      out.v = std::move(words);
      return true;
    }
    case ParamType::Block:
      if (!node.IsNull() && !node.IsMap()) {
        error(place, quoted(qualified) + " expects a block of keys, got " + describeNode(node));
        return false;
      }
      out.v = std::make_shared<Params>(block(*d.sub, node, qualified, place));
      return true;
    case ParamType::BlockList: {
      if (node.IsNull()) {  // "holes:" with nothing: no blocks, as "rock:" is an empty block
        out.v = std::vector<Params>{};
        return true;
      }
      if (!node.IsSequence()) {
        error(place, quoted(qualified) + " expects a list of blocks, got " + describeNode(node));
        return false;
      }
      std::vector<Params> list;
      for (std::size_t i = 0; i < node.size(); ++i) {
        const std::string item_path = qualified + "[" + std::to_string(i) + "]";
        const Place item_place = at(node[i], place);
        if (!node[i].IsMap()) {
          error(item_place, quoted(item_path) + " expects a block of keys, got " + describeNode(node[i]));
          continue;
        }
        list.push_back(block(*d.sub, node[i], item_path, item_place));
      }
      out.v = std::move(list);
      return true;
    }
  }
  return false;
}

Params Validator::block(const ParamSpec& spec, const YAML::Node& node, const std::string& path, Place where) const {
  Params p;
  p.where_ = where;
  p.path_ = path;
  const auto qualify = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  for (const ParamDecl& d : spec.decls()) p.values[d.name] = defaultValue(d, qualify(d.name), where);

  const bool readable = node.IsDefined() && !node.IsNull();
  if (readable && !node.IsMap()) {
    // One error says it all: no "missing key" for each required one.
    error(where, (path.empty() ? std::string("the file") : quoted(path)) + " expects a block of keys, got " +
                     describeNode(node));
    return p;
  }

  if (spec.isValidatedByOwner()) return p;

  std::vector<std::string> names;
  for (const ParamDecl& d : spec.decls()) names.push_back(d.name);
  names.insert(names.end(), spec.allowedKeys().begin(), spec.allowedKeys().end());

  std::map<std::string, Place> seen;
  if (readable) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const YAML::Node key = it->first;
      const YAML::Node value = it->second;
      const Place key_place = at(key, where);
      if (!key.IsScalar()) {
        error(key_place, "a key must be a plain word" + (path.empty() ? "" : " in " + path));
        continue;
      }
      const std::string& name = key.Scalar();
      if (const auto [first, inserted] = seen.emplace(name, key_place); !inserted) {
        error(key_place, duplicateKeyMessage(name, path, first->second));
        continue;
      }
      if (const ParamDecl* d = spec.find(name)) {
        Params::Value v;
        // A missing value ("E:") has its mark at the next line: point at the key instead.
        const Place value_place = value.IsNull() ? key_place : at(value, key_place);
        if (read(*d, value, qualify(name), value_place, v)) {
          v.given = true;
          v.place = value_place;
          p.values[name] = std::move(v);
        }
        continue;
      }
      if (std::find(spec.allowedKeys().begin(), spec.allowedKeys().end(), name) != spec.allowedKeys().end()) {
        p.extras[name] = value.IsScalar() ? value.Scalar() : (value.IsNull() ? "" : YAML::Dump(value));
        continue;
      }
      std::string message = "unknown key " + quoted(name) + (path.empty() ? "" : " in " + path);
      const std::string near = didYouMean(name, names);
      if (!near.empty()) message += " (did you mean " + quoted(near) + "?)";
      error(key_place, message);
    }
  }

  for (const ParamDecl& d : spec.decls()) {
    if (!d.required || seen.count(d.name)) continue;
    std::string message = "missing required key " + quoted(d.name) + (path.empty() ? "" : " in " + path);
    if (!d.doc.empty() || !d.unit.empty())
      message +=
          " (" + d.doc + (d.doc.empty() || d.unit.empty() ? "" : ", ") + (d.unit.empty() ? "" : "in " + d.unit) + ")";
    error(where, message);
  }
  return p;
}

// Walks every mapping once: an alias is the node it names (the same mark), so a YAML bomb of
// aliases costs its distinct nodes, not its expansion.
void duplicateKeys(const YAML::Node& node, const std::string& path, const std::string& file, Diagnostics& diags,
                   std::set<std::size_t>& visited) {
  if (!node.IsMap() && !node.IsSequence()) return;
  const YAML::Mark mark = node.Mark();
  if (mark.pos >= 0 && !visited.insert(static_cast<std::size_t>(mark.pos)).second) return;
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      duplicateKeys(node[i], path + "[" + std::to_string(i) + "]", file, diags, visited);
    return;
  }
  std::map<std::string, Place> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) continue;  // validate() says a key must be a word
    const std::string& key = it->first.Scalar();
    const Place place = placeOf(it->first, file);
    if (const auto [first, inserted] = seen.emplace(key, place); !inserted)
      diags.error(place, duplicateKeyMessage(key, path, first->second));
    duplicateKeys(it->second, path.empty() ? key : path + "." + key, file, diags, visited);
  }
}

}  // namespace

void checkDuplicateKeys(const YAML::Node& root, const std::string& file, Diagnostics& diags) {
  std::set<std::size_t> visited;
  duplicateKeys(root, "", file, diags, visited);
}

Params validate(const ParamSpec& spec, const YAML::Node& node, const std::string& file, const std::string& path,
                Diagnostics& diags) {
  return Validator(file, diags).block(spec, node, path, placeOf(node, file));
}

}  // namespace crackle
