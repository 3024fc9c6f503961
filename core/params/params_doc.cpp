#include "crackle/params_doc.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "params_detail.hpp"

namespace crackle {

namespace {

nlohmann::json defaultJson(const ParamDecl& d) {
  if (d.type == ParamType::Block || d.type == ParamType::BlockList) return nullptr;
  return std::visit(
      [](const auto& v) -> nlohmann::json {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::monostate>) return nullptr;
        else return v;
      },
      d.default_value);
}

// Choices read as a range would: "maxc | gof | mbs".
std::string rangeOrChoices(const ParamDecl& d) {
  if (d.choices.empty()) return d.rangeText();
  std::string s;
  for (const std::string& c : d.choices) s += (s.empty() ? "" : " | ") + c;
  return s;
}

std::string defaultCell(const ParamDecl& d) {
  if (d.required) return "required";
  if (d.type == ParamType::Block) return detail::blockAlwaysPresent(d) ? "(defaults)" : "(optional)";
  if (d.type == ParamType::BlockList) return "[]";
  if (std::holds_alternative<std::monostate>(d.default_value)) return "(optional)";
  return d.defaultText();
}

std::string typeCell(const ParamDecl& d) {
  std::string t = toString(d.type);
  if (d.list_size >= 0) {
    t += '[';
    t += std::to_string(d.list_size);
    t += ']';
  }
  return t;
}

// One table row per parameter, nested blocks flattened below their parent.
struct Row {
  int depth;
  std::string name, type, unit, def, range, doc;
};

// Text shows nesting by indentation (`qualify` false), Markdown by dotted names.
void collectRows(const ParamSpec& spec, int depth, const std::string& prefix, bool qualify, std::vector<Row>& rows) {
  for (const ParamDecl& d : spec.decls()) {
    std::string doc = d.doc;
    for (std::size_t k = 0; k < d.reads.size(); ++k) doc += (k ? ", " : "; reads its result's ") + d.reads[k];
    rows.push_back({depth, prefix + d.name, typeCell(d), d.unit, defaultCell(d), rangeOrChoices(d), doc});
    if (!d.sub) continue;
    const std::string inner = qualify ? prefix + d.name + (d.type == ParamType::BlockList ? "[]." : ".") : "";
    collectRows(*d.sub, depth + 1, inner, qualify, rows);
  }
}

std::string escapeCell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

nlohmann::json toJson(const ParamSpec& spec) {
  nlohmann::json params = nlohmann::json::array();
  for (const ParamDecl& d : spec.decls()) {
    nlohmann::json p = {{"name", d.name},
                        {"type", toString(d.type)},
                        {"unit", d.unit},
                        {"default", defaultJson(d)},
                        {"default_text", d.defaultText()},
                        {"range", d.rangeText()},
                        {"choices", d.choices},
                        {"doc", d.doc},
                        {"required", d.required}};
    if (d.list_size >= 0) p["size"] = d.list_size;
    if (d.sub) {
      p["params"] = toJson(*d.sub)["params"];
      if (d.type == ParamType::Block) p["always"] = detail::blockAlwaysPresent(d);
    }
    params.push_back(std::move(p));
  }
  nlohmann::json j = {{"doc", spec.doc()}, {"params", std::move(params)}};
  if (!spec.allowedKeys().empty()) j["allowed_keys"] = spec.allowedKeys();
  return j;
}

std::string toText(const ParamSpec& spec, int indent) {
  std::vector<Row> rows;
  collectRows(spec, 0, "", false, rows);
  const std::string margin(static_cast<std::size_t>(std::max(indent, 0)), ' ');
  if (rows.empty()) return margin + "(no parameters)\n";
  const Row header{0, "name", "type", "unit", "default", "range", "doc"};
  std::array<std::size_t, 5> width{};
  const auto measure = [&](const Row& r) {
    const std::array<std::size_t, 5> w{2 * static_cast<std::size_t>(r.depth) + r.name.size(), r.type.size(),
                                       r.unit.size(), r.def.size(), r.range.size()};
    for (std::size_t i = 0; i < w.size(); ++i) width[i] = std::max(width[i], w[i]);
  };
  measure(header);
  for (const Row& r : rows) measure(r);

  std::string out;
  const auto print = [&](const Row& r) {
    std::string line = margin + std::string(2 * static_cast<std::size_t>(r.depth), ' ') + r.name;
    const std::array<const std::string*, 5> cells{&r.type, &r.unit, &r.def, &r.range, &r.doc};
    std::size_t column = margin.size() + width[0];
    for (std::size_t i = 0; i < cells.size(); ++i) {
      line.resize(column + 2, ' ');
      line += *cells[i];
      if (i + 1 < cells.size()) column += 2 + width[i + 1];
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  };
  print(header);
  for (const Row& r : rows) print(r);
  return out;
}

std::string toMarkdown(const ParamSpec& spec) {
  std::vector<Row> rows;
  collectRows(spec, 0, "", true, rows);
  std::string out = "| name | type | unit | default | range | description |\n|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    const auto code = [](const std::string& s) {
      return s.empty() ? s : std::string(1, '`').append(escapeCell(s)) + '`';
    };
    for (const std::string& cell :
         {code(r.name), r.type, escapeCell(r.unit), code(r.def), escapeCell(r.range), escapeCell(r.doc)})
      out.append("| ").append(cell).append(" ");
    out += "|\n";
  }
  return out;
}

}  // namespace crackle
