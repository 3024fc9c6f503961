// The b-positive estimator (van der Elst 2021, JGR 126, e2020JB021027): b from the positive
// magnitude differences of consecutive events, dM_i = M_i - M_(i-1) >= dM_c, which an
// incomplete catalogue after large events does not bias. Maximum likelihood (Aki-Utsu) on the
// differences: b+ = log10(e) / (mean(dM) - dM_c).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "crackle/plugin_export.hpp"
#include "crackle/post_processor.hpp"

namespace {

class BPositive final : public crackle::PostProcessor {
 public:
  static constexpr const char* kType = "b_positive";
  static std::string doc() { return "b-value from positive differences of consecutive magnitudes (van der Elst 2021)"; }
  static crackle::ParamSpec validParams() {
    crackle::ParamSpec s(doc());
    s.real("min_difference", 0.2, "", "dM_c, the smallest difference kept").above(0);
    s.integer("min_differences", 10, "fewer differences kept: not estimable").atLeast(2);
    return s;
  }
  explicit BPositive(const crackle::Params& p) : dmc_(p.real("min_difference")), min_n_(p.integer("min_differences")) {}

  nlohmann::json run(crackle::PostContext& ctx) override {
    const crackle::Catalog& c = ctx.events;
    std::vector<std::size_t> order(c.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return c.time[a] < c.time[b]; });
    double sum = 0.0;
    long n = 0;
    for (std::size_t k = 1; k < order.size(); ++k)
      if (const double dm = c.magnitude[order[k]] - c.magnitude[order[k - 1]]; dm >= dmc_) {
        sum += dm;
        ++n;
      }
    if (n < min_n_)
      throw crackle::InputError("b-positive: " + std::to_string(n) + " differences >= " + std::to_string(dmc_) +
                                ", fewer than min_differences");
    const double excess = sum / static_cast<double>(n) - dmc_;
    return {{"b_positive", std::numbers::log10e / excess}, {"differences", n}, {"min_difference", dmc_}};
  }

 private:
  double dmc_;
  long min_n_;
};

}  // namespace

CRACKLE_PLUGIN("b_positive", "0.1.0")
void crackle_register(crackle::Registry& r) { r.add<BPositive>(); }
