// Declarations (ParamDecl, ParamSpec) and the reading side (Params). Validation of a YAML
// block against a spec lives in params_validate.cpp.
#include "crackle/params.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "crackle/units.hpp"
#include "params_detail.hpp"

namespace crackle {

const char* toString(ParamType t) {
  switch (t) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::String: return "string";
    case ParamType::Choice: return "choice";
    case ParamType::RealList: return "real_list";
    case ParamType::StringList: return "string_list";
    case ParamType::Block: return "block";
    case ParamType::BlockList: return "block_list";
  }
  return "unknown";
}

namespace detail {

std::string formatNumber(double x) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  if (ec != std::errc{}) return std::to_string(x);
  std::string s(buf, end);
  // printf style writes "e+07"; "e7" reads better in a table.
  const std::size_t e = s.find('e');
  if (e != std::string::npos) {
    std::string mantissa = s.substr(0, e);
    std::string exponent = s.substr(e + 1);
    const bool negative = exponent[0] == '-';
    if (exponent[0] == '-' || exponent[0] == '+') exponent.erase(0, 1);
    exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
    s = mantissa + "e" + (negative ? "-" : "") + exponent;
  }
  return s;
}

bool hasRequired(const ParamSpec& spec) {
  return std::any_of(spec.decls().begin(), spec.decls().end(), [](const ParamDecl& d) { return d.required; });
}

}  // namespace detail

// ---- ParamDecl ------------------------------------------------------------------------------

ParamDecl& ParamDecl::atLeast(double v) {
  min = v;
  min_exclusive = false;
  return *this;
}
ParamDecl& ParamDecl::above(double v) {
  min = v;
  min_exclusive = true;
  return *this;
}
ParamDecl& ParamDecl::atMost(double v) {
  max = v;
  max_exclusive = false;
  return *this;
}
ParamDecl& ParamDecl::below(double v) {
  max = v;
  max_exclusive = true;
  return *this;
}
ParamDecl& ParamDecl::size(int n) {
  list_size = n;
  return *this;
}
ParamDecl& ParamDecl::points() {
  pairs = true;
  return *this;
}
ParamDecl& ParamDecl::readsResult(std::vector<std::string> keys) {
  reads = std::move(keys);
  return *this;
}

namespace {
std::string joinList(const std::vector<std::string>& items) {
  std::string s = "[";
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s + "]";
}
std::string withUnit(std::string text, const std::string& unit) { return unit.empty() ? text : text + " " + unit; }
}  // namespace

std::string ParamDecl::defaultText() const {
  using detail::formatNumber;
  if (type == ParamType::Block || type == ParamType::BlockList) return "";
  if (const auto* d = std::get_if<double>(&default_value)) return withUnit(formatNumber(*d), unit);
  if (const auto* l = std::get_if<long>(&default_value)) return std::to_string(*l);
  if (const auto* b = std::get_if<bool>(&default_value)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&default_value)) return s->empty() ? "\"\"" : *s;
  if (const auto* v = std::get_if<std::vector<double>>(&default_value)) {
    std::vector<std::string> items;
    for (double x : *v) items.push_back(formatNumber(x));
    return withUnit(joinList(items), unit);
  }
  if (const auto* v = std::get_if<std::vector<std::string>>(&default_value)) return joinList(*v);
  return "";
}

std::string ParamDecl::rangeText() const {
  using detail::formatNumber;
  if (min && max)
    return std::string(min_exclusive ? "(" : "[")
        .append(formatNumber(*min))
        .append(", ")
        .append(formatNumber(*max))
        .append(max_exclusive ? ")" : "]");
  if (min) return std::string(min_exclusive ? "> " : ">= ").append(formatNumber(*min));
  if (max) return std::string(max_exclusive ? "< " : "<= ").append(formatNumber(*max));
  return "";
}

// ---- ParamSpec ------------------------------------------------------------------------------

ParamSpec::ParamSpec(std::string doc) : doc_(std::move(doc)) {}

// Mistakes here are the plugin author's, found the first time the spec is built.
ParamDecl& ParamSpec::push(ParamDecl d) {
  if (d.name.empty()) throw std::logic_error("a parameter needs a name");
  if (find(d.name)) throw std::logic_error("parameter '" + d.name + "' is declared twice");
  try {
    parseUnit(d.unit);
  } catch (const std::invalid_argument& e) {
    throw std::logic_error("parameter '" + d.name + "' declares a bad unit: " + e.what());
  }
  decls_.push_back(std::move(d));
  return decls_.back();
}

namespace {
ParamDecl makeDecl(const std::string& name, ParamType type, const std::string& unit, const std::string& doc) {
  ParamDecl d;
  d.name = name;
  d.type = type;
  d.unit = unit;
  d.doc = doc;
  return d;
}
}  // namespace

ParamDecl& ParamSpec::real(const std::string& name, double def, const std::string& unit, const std::string& doc) {
  ParamDecl d = makeDecl(name, ParamType::Real, unit, doc);
  d.default_value = def;
  return push(std::move(d));
}

ParamDecl& ParamSpec::realRequired(const std::string& name, const std::string& unit, const std::string& doc) {
  ParamDecl d = makeDecl(name, ParamType::Real, unit, doc);
  d.required = true;
  return push(std::move(d));
}

ParamDecl& ParamSpec::realOptional(const std::string& name, const std::string& unit, const std::string& doc) {
  return push(makeDecl(name, ParamType::Real, unit, doc));
}

ParamDecl& ParamSpec::integer(const std::string& name, long def, const std::string& doc) {
  ParamDecl d = makeDecl(name, ParamType::Integer, "", doc);
  d.default_value = def;
  return push(std::move(d));
}

ParamDecl& ParamSpec::boolean(const std::string& name, bool def, const std::string& doc) {
  ParamDecl d = makeDecl(name, ParamType::Boolean, "", doc);
  d.default_value = def;
  return push(std::move(d));
}

ParamDecl& ParamSpec::string(const std::string& name, const std::string& def, const std::string& doc) {
  ParamDecl d = makeDecl(name, ParamType::String, "", doc);
  d.default_value = def;
  return push(std::move(d));
}

ParamDecl& ParamSpec::stringRequired(const std::string& name, const std::string& doc) {
  ParamDecl d = makeDecl(name, ParamType::String, "", doc);
  d.required = true;
  return push(std::move(d));
}

ParamDecl& ParamSpec::choice(const std::string& name, const std::string& def, std::vector<std::string> choices,
                             const std::string& doc) {
  if (std::find(choices.begin(), choices.end(), def) == choices.end())
    throw std::logic_error("default '" + def + "' of parameter '" + name + "' is not one of its choices");
  ParamDecl d = makeDecl(name, ParamType::Choice, "", doc);
  d.default_value = def;
  d.choices = std::move(choices);
  return push(std::move(d));
}

ParamDecl& ParamSpec::realList(const std::string& name, std::vector<double> def, const std::string& unit,
                               const std::string& doc) {
  ParamDecl d = makeDecl(name, ParamType::RealList, unit, doc);
  d.default_value = std::move(def);
  return push(std::move(d));
}

ParamDecl& ParamSpec::realListRequired(const std::string& name, const std::string& unit, const std::string& doc) {
  ParamDecl d = makeDecl(name, ParamType::RealList, unit, doc);
  d.required = true;
  return push(std::move(d));
}

ParamDecl& ParamSpec::stringList(const std::string& name, std::vector<std::string> def, const std::string& doc) {
  ParamDecl d = makeDecl(name, ParamType::StringList, "", doc);
  d.default_value = std::move(def);
  return push(std::move(d));
}

ParamDecl& ParamSpec::block(const std::string& name, ParamSpec sub, const std::string& doc, bool always) {
  ParamDecl d = makeDecl(name, ParamType::Block, "", doc);
  if (always && detail::hasRequired(sub))
    throw std::logic_error("block '" + name + "' cannot be always present: it has required parameters");
  if (always) d.default_value = true;  // see detail::blockAlwaysPresent
  d.sub = std::make_shared<const ParamSpec>(std::move(sub));
  return push(std::move(d));
}

ParamDecl& ParamSpec::blockList(const std::string& name, ParamSpec sub, const std::string& doc) {
  ParamDecl d = makeDecl(name, ParamType::BlockList, "", doc);
  d.sub = std::make_shared<const ParamSpec>(std::move(sub));
  return push(std::move(d));
}

const ParamDecl* ParamSpec::find(const std::string& name) const {
  for (const ParamDecl& d : decls_)
    if (d.name == name) return &d;
  return nullptr;
}

// ---- Params ---------------------------------------------------------------------------------

namespace {

// What a stored value is, for "is a ..., not a ..." messages.
const char* kindOf(const Params::Value& v) {
  static constexpr const char* names[] = {"absent",          "a real number", "an integer",
                                          "a boolean",       "a string",      "a list of numbers",
                                          "a list of words", "a block",       "a list of blocks"};
  return names[v.v.index()];
}

template <class T>
const T& get(const Params& p, const Params::Value& v, const std::string& name, const char* wanted) {
  if (const T* x = std::get_if<T>(&v.v)) return *x;
  const std::string qualified = p.dottedPath().empty() ? name : p.dottedPath() + "." + name;
  if (std::holds_alternative<std::monostate>(v.v))
    throw InputError(p.where(), "missing '" + qualified + "': it is needed here");
  throw InputError(v.place, "'" + qualified + "' is " + kindOf(v) + ", not " + wanted);
}

}  // namespace

const Params::Value& Params::at(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end())
    throw std::logic_error("parameter '" + name + "' was never declared" + (path_.empty() ? "" : " in " + path_));
  return it->second;
}

double Params::real(const std::string& name) const {
  const Value& v = at(name);
  if (const long* i = std::get_if<long>(&v.v)) return static_cast<double>(*i);
  return get<double>(*this, v, name, "a real number");
}

long Params::integer(const std::string& name) const { return get<long>(*this, at(name), name, "an integer"); }

bool Params::boolean(const std::string& name) const { return get<bool>(*this, at(name), name, "a boolean"); }

const std::string& Params::string(const std::string& name) const {
  return get<std::string>(*this, at(name), name, "a string");
}

const std::vector<double>& Params::realList(const std::string& name) const {
  return get<std::vector<double>>(*this, at(name), name, "a list of numbers");
}

const std::vector<std::string>& Params::stringList(const std::string& name) const {
  return get<std::vector<std::string>>(*this, at(name), name, "a list of words");
}

const Params& Params::block(const std::string& name) const {
  return *get<std::shared_ptr<Params>>(*this, at(name), name, "a block");
}

const std::vector<Params>& Params::blocks(const std::string& name) const {
  return get<std::vector<Params>>(*this, at(name), name, "a list of blocks");
}

bool Params::has(const std::string& name) const { return !std::holds_alternative<std::monostate>(at(name).v); }

bool Params::given(const std::string& name) const { return at(name).given; }

Place Params::place(const std::string& name) const {
  const Value& v = at(name);
  return v.given ? v.place : where_;
}

std::optional<std::string> Params::extra(const std::string& key) const {
  const auto it = extras.find(key);
  if (it == extras.end()) return std::nullopt;
  return it->second;
}

// ---- Suggestions and places -----------------------------------------------------------------

namespace {
// Levenshtein distance with adjacent transpositions counted as one edit ("strenght").
std::size_t editDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  const auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
    }
  return at(n, m);
}
}  // namespace

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::size_t cutoff = 1 + word.size() / 5;  // as MOOSE does
  std::string best;
  std::size_t best_distance = cutoff + 1;
  for (const std::string& c : candidates) {
    const std::size_t dist = editDistance(word, c);
    if (dist < best_distance) best = c, best_distance = dist;
  }
  if (!best.empty() || word.size() < 4) return best;
  // A key written without its qualifier ('bulk_modulus' for 'fluid_bulk_modulus'), or with a
  // word too many: one candidate that holds the word, or is held by it.
  for (const std::string& c : candidates)
    if (c.size() >= 4 && (c.find(word) != std::string::npos || word.find(c) != std::string::npos)) {
      if (!best.empty()) return {};  // ambiguous
      best = c;
    }
  return best;
}

namespace {
// Few entries (one per --set and per node it copies): a linear search by identity.
thread_local std::vector<std::pair<YAML::Node, Place>> noted_places;
}  // namespace

void notePlace(const YAML::Node& node, Place place) { noted_places.emplace_back(node, std::move(place)); }

NotedPlaces::NotedPlaces() : begin_(noted_places.size()) {}
NotedPlaces::~NotedPlaces() {
  noted_places.erase(noted_places.begin() + static_cast<std::ptrdiff_t>(std::min(begin_, noted_places.size())),
                     noted_places.end());
}

Place placeOf(const YAML::Node& node, const std::string& file) {
  if (!node.IsDefined()) return Place{file};
  for (auto it = noted_places.rbegin(); it != noted_places.rend(); ++it)
    if (it->first.is(node)) return it->second;
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return Place{file};
  return Place{file, mark.line + 1, mark.column + 1};
}

}  // namespace crackle
