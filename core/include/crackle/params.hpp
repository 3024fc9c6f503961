#pragma once
// Parameters are declared once per type (name, type, unit, default, range, doc); from that
// one declaration come validation of a scene, `crackle plugins` and the docs' tables.
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "crackle/error.hpp"

namespace YAML {
class Node;
}

namespace crackle {

enum class ParamType { Real, Integer, Boolean, String, Choice, RealList, StringList, Block, BlockList };
const char* toString(ParamType);

class ParamSpec;

// One declared parameter. Numbers (default, bounds) are in the declared `unit`; a bare number
// in a scene is read in that unit too, a number with a unit is converted and its dimension
// checked. Values handed to the plugin are SI (angles in radians).
struct ParamDecl {
  std::string name;
  ParamType type = ParamType::Real;
  std::string unit;  // declared unit, e.g. "Pa", "deg", "m", "" (dimensionless)
  std::string doc;
  bool required = false;
  // Default in the declared unit (Real/Integer/Boolean/String/Choice/RealList/StringList).
  std::variant<std::monostate, double, long, bool, std::string, std::vector<double>, std::vector<std::string>>
      default_value;
  std::optional<double> min, max;  // in the declared unit
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> choices;      // Choice
  int list_size = -1;                    // RealList/StringList: required length, -1 any
  bool pairs = false;                    // RealList: may be written as [[x, y], ...] (read flat)
  std::shared_ptr<const ParamSpec> sub;  // Block/BlockList
  // A String naming another entry (of a pipeline) whose result this type reads: the keys it
  // reads, checked against what that entry's type declares it gives (ParamSpec::gives).
  std::vector<std::string> reads;

  // Fluent modifiers, so that a declaration reads as one line.
  ParamDecl& atLeast(double v);  // v <= x
  ParamDecl& above(double v);    // v <  x
  ParamDecl& atMost(double v);   // x <= v
  ParamDecl& below(double v);    // x <  v
  ParamDecl& size(int n);        // lists
  ParamDecl& points();           // a RealList of points: [[x0, y0], [x1, y1], ...] or flat
  ParamDecl& readsResult(std::vector<std::string> keys);
  std::string defaultText() const;  // "30 deg", "[0, 0] m", "" when none
  std::string rangeText() const;    // "> 0", "[0, 0.5)", ""
};

// The declarations of one type (or one core block of the scene), in declaration order.
class ParamSpec {
 public:
  explicit ParamSpec(std::string doc = {});
  const std::string& doc() const { return doc_; }

  ParamDecl& real(const std::string& name, double def, const std::string& unit, const std::string& doc);
  ParamDecl& realRequired(const std::string& name, const std::string& unit, const std::string& doc);
  // A real with no default that may be left out (Params::has tells).
  ParamDecl& realOptional(const std::string& name, const std::string& unit, const std::string& doc);
  ParamDecl& integer(const std::string& name, long def, const std::string& doc);
  ParamDecl& boolean(const std::string& name, bool def, const std::string& doc);
  ParamDecl& string(const std::string& name, const std::string& def, const std::string& doc);
  ParamDecl& stringRequired(const std::string& name, const std::string& doc);
  ParamDecl& choice(const std::string& name, const std::string& def, std::vector<std::string> choices,
                    const std::string& doc);
  ParamDecl& realList(const std::string& name, std::vector<double> def, const std::string& unit,
                      const std::string& doc);
  ParamDecl& realListRequired(const std::string& name, const std::string& unit, const std::string& doc);
  ParamDecl& stringList(const std::string& name, std::vector<std::string> def, const std::string& doc);
  // Optional nested block; absent -> Params::has false, unless the sub-spec is all defaults
  // and `always` is set, in which case the defaults are filled in.
  ParamDecl& block(const std::string& name, ParamSpec sub, const std::string& doc, bool always = false);
  ParamDecl& blockList(const std::string& name, ParamSpec sub, const std::string& doc);

  const std::vector<ParamDecl>& decls() const { return decls_; }
  // The keys of the result a type's entry gives, which others may read (readsResult); checked
  // against each result it returns.
  void gives(std::vector<std::string> keys) { gives_ = std::move(keys); }
  const std::vector<std::string>& given() const { return gives_; }
  const ParamDecl* find(const std::string& name) const;
  // Keys accepted without a declaration (e.g. "type" of a plugin block).
  void allowKey(const std::string& key) { extra_keys_.push_back(key); }
  const std::vector<std::string>& allowedKeys() const { return extra_keys_; }
  // A block whose keys its owner validates (a plugin block, against its type's declaration):
  // validate() checks only that it is a mapping. Its place in the docs stays.
  ParamSpec& validatedByOwner() {
    by_owner_ = true;
    return *this;
  }
  bool isValidatedByOwner() const { return by_owner_; }

 private:
  ParamDecl& push(ParamDecl d);
  std::string doc_;
  std::vector<ParamDecl> decls_;
  std::vector<std::string> extra_keys_, gives_;
  bool by_owner_ = false;
};

// Validated values (SI), with the place each was written for later error messages.
class Params {
 public:
  Params() = default;
  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& string(const std::string& name) const;  // String and Choice
  const std::vector<double>& realList(const std::string& name) const;
  const std::vector<std::string>& stringList(const std::string& name) const;
  const Params& block(const std::string& name) const;
  const std::vector<Params>& blocks(const std::string& name) const;
  // A value is present (given, or defaulted). False for an optional real or block left out.
  bool has(const std::string& name) const;
  // The user wrote the key (not a default).
  bool given(const std::string& name) const;
  // Where the key was written; the block's own place when it was not.
  Place place(const std::string& name) const;
  const Place& where() const { return where_; }
  // The keys accepted by allowKey (e.g. "type"), as written.
  std::optional<std::string> extra(const std::string& key) const;
  std::string dottedPath() const { return path_; }

  // Used by validate(); plugins read values only.
  struct Value {
    std::variant<std::monostate, double, long, bool, std::string, std::vector<double>, std::vector<std::string>,
                 std::shared_ptr<Params>, std::vector<Params>>
        v;
    bool given = false;
    Place place;
  };
  std::map<std::string, Value> values;
  std::map<std::string, std::string> extras;
  Place where_;
  std::string path_;

 private:
  const Value& at(const std::string& name) const;
};

// Checks a YAML mapping against a spec. Walks the user's keys: an unknown key is an error
// with "did you mean ...?"; a wrong type, a unit of the wrong dimension, or a value out of range
// is an error at the key's place. Every error is added to `diags`; the returned Params holds
// what could be read (defaults elsewhere). `path` is the dotted path for messages ("materials.rock").
Params validate(const ParamSpec& spec, const YAML::Node& node, const std::string& file, const std::string& path,
                Diagnostics& diags);

// The nearest of `candidates` to `word` within an edit distance of 1 + len/5, or "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

// Place of a YAML node (1-based), in `file`; a node given a place by notePlace has that one.
Place placeOf(const YAML::Node& node, const std::string& file);

// Gives `node` a place that its mark cannot: a `--set` value (parsed from the option's text,
// its mark is line 1 of nothing) is placed at the option; a copy of a node at the original.
// The places are forgotten when the innermost NotedPlaces alive on this thread ends.
void notePlace(const YAML::Node& node, Place place);
class NotedPlaces {
 public:
  NotedPlaces();
  ~NotedPlaces();
  NotedPlaces(const NotedPlaces&) = delete;
  NotedPlaces& operator=(const NotedPlaces&) = delete;

 private:
  std::size_t begin_;
};

// A key given twice in one mapping, anywhere in the document: yaml-cpp keeps both and reads
// the first, silently. Each is an error at the second key naming the first's place.
void checkDuplicateKeys(const YAML::Node& root, const std::string& file, Diagnostics& diags);

}  // namespace crackle
