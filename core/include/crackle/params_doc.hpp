#pragma once
// Documentation of a ParamSpec, generated from its declarations: `crackle plugins [--json]`
// and the parameter tables of docs/.
#include <string>

#include <nlohmann/json.hpp>

#include "crackle/params.hpp"

namespace crackle {

// {"doc": ..., "params": [{name, type, unit, default, default_text, range, choices, doc,
// required}, ...]};
// a block's or block list's own parameters sit under its "params". Defaults are in the
// declared unit, as in the declaration.
nlohmann::json toJson(const ParamSpec& spec);

// An aligned table (name, type, unit, default, range, doc), nested blocks indented below
// their name; every line starts with `indent` spaces.
std::string toText(const ParamSpec& spec, int indent = 0);

// A Markdown table; nested parameters are named by their dotted path ("holes[].radius").
std::string toMarkdown(const ParamSpec& spec);

}  // namespace crackle
