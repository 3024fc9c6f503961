// The documentation views of a spec: ParamDecl texts, JSON, aligned text and Markdown.
#include <doctest/doctest.h>

#include <sstream>
#include <string>
#include <vector>

#include "crackle/params_doc.hpp"

using namespace crackle;

namespace {
ParamSpec docSpec() {
  ParamSpec hole("a hole");
  hole.realRequired("radius", "m", "radius").above(0);
  ParamSpec s("a test spec");
  s.realRequired("E", "Pa", "Young's modulus").above(0);
  s.real("nu", 0.25, "", "Poisson's ratio").atLeast(0).below(0.5);
  s.real("friction_angle", 30, "deg", "friction angle");
  s.real("pressure", 25e6, "Pa", "pressure");
  s.realList("origin", {0, 0}, "m", "origin").size(2);
  s.choice("mc", "maxc", {"maxc", "gof", "mbs"}, "completeness method");
  s.integer("seed", 7, "seed").atMost(100);
  s.blockList("holes", hole, "holes | pores");
  s.allowKey("type");
  return s;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}
}  // namespace

TEST_CASE("default and range texts") {
  const ParamSpec s = docSpec();
  CHECK(s.find("friction_angle")->defaultText() == "30 deg");
  CHECK(s.find("origin")->defaultText() == "[0, 0] m");
  CHECK(s.find("pressure")->defaultText() == "2.5e7 Pa");
  CHECK(s.find("E")->defaultText() == "");
  CHECK(s.find("E")->rangeText() == "> 0");
  CHECK(s.find("nu")->rangeText() == "[0, 0.5)");
  CHECK(s.find("seed")->rangeText() == "<= 100");
  CHECK(s.find("friction_angle")->rangeText() == "");
  CHECK(s.find("mc")->defaultText() == "maxc");
  CHECK(s.find("seed")->defaultText() == "7");
  CHECK(s.find("missing") == nullptr);
  CHECK(std::string(toString(ParamType::BlockList)) == "block_list");
}

TEST_CASE("json holds every field, nested under params") {
  const nlohmann::json j = toJson(docSpec());
  CHECK(j["doc"] == "a test spec");
  REQUIRE(j["params"].size() == 8);
  const auto& e = j["params"][0];
  CHECK(e["name"] == "E");
  CHECK(e["type"] == "real");
  CHECK(e["unit"] == "Pa");
  CHECK(e["default"].is_null());
  CHECK(e["range"] == "> 0");
  CHECK(e["required"] == true);
  CHECK(e["doc"] == "Young's modulus");
  CHECK(j["params"][1]["default"] == 0.25);
  CHECK(j["params"][2]["default_text"] == "30 deg");
  CHECK(j["params"][4]["default"] == std::vector<double>{0, 0});
  CHECK(j["params"][4]["size"] == 2);
  CHECK(j["params"][5]["choices"] == std::vector<std::string>{"maxc", "gof", "mbs"});
  CHECK(j["params"][6]["default"] == 7);
  const auto& holes = j["params"][7];
  CHECK(holes["type"] == "block_list");
  REQUIRE(holes["params"].size() == 1);
  CHECK(holes["params"][0]["name"] == "radius");
  CHECK(j["allowed_keys"] == std::vector<std::string>{"type"});
}

TEST_CASE("text table is aligned") {
  const std::string text = toText(docSpec(), 4);
  const auto rows = lines(text);
  REQUIRE(rows.size() == 1 + 8 + 1);  // header, parameters, the nested radius
  const std::size_t type_column = rows[0].find("type");
  CHECK(rows[0].rfind("    name", 0) == 0);
  for (const std::string& row : rows) {
    CAPTURE(row);
    CHECK(row.rfind("    ", 0) == 0);
    CHECK(row[type_column - 1] == ' ');
    CHECK(row[type_column] != ' ');
  }
  CHECK(rows[9].find("      radius") == 0);  // nested: two more spaces
  CHECK(rows[1].find("required") != std::string::npos);
  CHECK(rows[6].find("maxc | gof | mbs") != std::string::npos);
}

TEST_CASE("an empty spec says so") { CHECK(toText(ParamSpec("nothing"), 2) == "  (no parameters)\n"); }

TEST_CASE("markdown table with dotted names") {
  const auto rows = lines(toMarkdown(docSpec()));
  REQUIRE(rows.size() == 2 + 9);
  CHECK(rows[0] == "| name | type | unit | default | range | description |");
  CHECK(rows[2] == "| `E` | real | Pa | `required` | > 0 | Young's modulus |");
  CHECK(rows[9].find("holes \\| pores") != std::string::npos);  // '|' escaped
  CHECK(rows[10] == "| `holes[].radius` | real | m | `required` | > 0 | radius |");
}
