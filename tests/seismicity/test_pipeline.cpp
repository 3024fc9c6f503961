// The post pipeline's contract between entries: the result keys one entry reads from another
// are declared and checked before anything runs, and an entry that fails leaves the others'.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <yaml-cpp/yaml.h>

#include "crackle/post_processor.hpp"
#include "plugin_fixture.hpp"
#include "synthetic.hpp"

using namespace crackle;

namespace {
std::string diagnostics(const std::string& yaml) {
  test::loadSeismicityPlugin();
  Diagnostics diags;
  validatePipeline(YAML::Load(yaml), "post.yaml", diags);
  std::string all;
  for (const auto& d : diags.list()) all += d.str() + "\n";
  return all;
}
}  // namespace

TEST_CASE("a figure reading keys its source entry's type does not give is refused at check, naming both") {
  // A d_value entry named b_value in place of the b-value estimator: the FMD figure would fail
  // after the run.
  const std::string swapped = diagnostics(
      "- {name: b_value, type: d_value}\n"
      "- {name: fmd, type: fmd_figure}\n");
  CHECK(swapped.find("post.yaml:2:3: error: post.fmd (fmd_figure) reads fmd, mc, a, b, sigma_b, method, mc_method, "
                     "bin, n from the result of 'b_value' (d_value), which declares only D, r_min") == 0);
  const std::string misspelt = diagnostics(
      "- {name: b_value, type: b_value}\n"
      "- {name: fmd, type: fmd_figure, b_value: bvalue}\n");
  CHECK(misspelt.find("error: post.fmd: no earlier pipeline entry named 'bvalue' (did you mean 'b_value'?)") !=
        std::string::npos);
  // The committed pairs pass.
  CHECK(diagnostics("- {type: b_value}\n- {type: fmd_figure}\n- {type: d_value}\n- {type: correlation_figure}\n") ==
        "");
}

TEST_CASE("an entry that fails is recorded as failed with its error, and the other entries' results are kept") {
  test::loadSeismicityPlugin();
  const std::filesystem::path out = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "seismicity_tmp" / "failed";
  std::filesystem::create_directories(out);
  PostState st;
  st.out_dir = out.string();
  st.share_dir = out.string();
  st.python = "/nonexistent/python3";  // the figure cannot run
  // 400 events of a Gutenberg-Richter law with b = 1.2 above M -2, scattered over a square.
  test::Sampler rng(7);
  for (int i = 0; i < 400; ++i) {
    Event e;
    e.id = i + 1;
    e.time = 0.01 * i;
    e.x = rng.uniform();
    e.y = rng.uniform();
    e.magnitude = -2.0 - std::log10(rng.uniform()) / 1.2;
    st.raw.push(e);
  }
  const nlohmann::json results =
      runPipeline(st, YAML::Load("- {type: b_value}\n- {type: fmd_figure}\n- {type: d_value}\n"), "post.yaml");
  CHECK(results["b_value"]["b"].get<double>() == doctest::Approx(1.2).epsilon(0.15));
  CHECK(results["d_value"].contains("D"));
  CHECK(results["fmd_figure"]["failed"] == true);
  CHECK(results["fmd_figure"]["error"].get<std::string>().find("python interpreter '/nonexistent/python3' not found") !=
        std::string::npos);
  CHECK_FALSE(results["b_value"].contains("failed"));
}

namespace {
// A pipeline of one b_value entry (method b_positive, or Aki-Utsu at a fixed Mc) on these events,
// in time order.
nlohmann::json bOf(const std::vector<double>& magnitudes, const std::string& entry) {
  test::loadSeismicityPlugin();
  const std::filesystem::path out = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "seismicity_tmp" / "b_plus";
  std::filesystem::create_directories(out);
  PostState st;
  st.out_dir = out.string();
  st.share_dir = out.string();
  for (std::size_t i = 0; i < magnitudes.size(); ++i) {
    Event e;
    e.id = static_cast<long>(i) + 1;
    e.time = 1e-3 * static_cast<double>(i);
    e.magnitude = magnitudes[i];
    st.raw.push(e);
  }
  return runPipeline(st, YAML::Load("- " + entry + "\n"), "post.yaml")["b"];
}
}  // namespace

TEST_CASE("b_positive equals the closed form on consecutive differences, and ignores a completeness it is not told") {
  // Differences in time order: 0.5, -0.3, 0.8, -0.1, 0.6; those >= dM_c = 0.2 are 0.5, 0.8, 0.6.
  const nlohmann::json hand = bOf({0.0, 0.5, 0.2, 1.0, 0.9, 1.5},
                                  "{name: b, type: b_value, method: b_positive, min_difference: 0.2, min_events: 2, "
                                  "mc: fixed, mc_value: -1}");
  const double b_hand = std::numbers::log10e / ((0.5 + 0.8 + 0.6) / 3.0 - 0.2);
  CHECK(hand["b"].get<double>() == doctest::Approx(b_hand).epsilon(1e-12));
  CHECK(hand["sigma_b"].get<double>() == doctest::Approx(b_hand / std::sqrt(3.0)).epsilon(1e-12));
  CHECK(hand["differences"] == 3);
  CHECK(hand["method"] == "b_positive");

  // 2e4 magnitudes of a Gutenberg-Richter law with b = 1 above M -6 (continuous), of which only
  // those above -5 were recorded: a completeness the analyst does not know.
  test::Sampler rng(11);
  std::vector<double> recorded;
  for (int i = 0; i < 20000; ++i)
    if (const double m = -6.0 + rng.exponential(std::numbers::ln10); m >= -5.0) recorded.push_back(m);
  const nlohmann::json plus = bOf(recorded, "{name: b, type: b_value, method: b_positive, mc: fixed, mc_value: -6}");
  const double b = plus["b"].get<double>(), sigma = plus["sigma_b"].get<double>();
  CHECK(std::abs(b - 1.0) < 4.0 * sigma);  // sigma about 0.03 from about 650 differences
  CHECK(sigma < 0.05);
  // Aki-Utsu told the same Mc is biased low by the missing magnitudes: by more than 5 of b+'s sigmas.
  const nlohmann::json aki = bOf(recorded, "{name: b, type: b_value, mc: fixed, mc_value: -6}");
  CHECK(aki["b"].get<double>() < 1.0 - 5.0 * sigma);
}
