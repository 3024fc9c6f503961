// A monitor: the time the first crack element broke, the time a given fraction of them had,
// and how many broke, into summary.json's `first_break`. It reads the elements the kernel hands
// it after each step and changes nothing.
#include <limits>
#include <nlohmann/json.hpp>

#include "crackle/model.hpp"
#include "crackle/plugin_export.hpp"
#include "crackle/process.hpp"

namespace {

class FirstBreak final : public crackle::Monitor {
 public:
  static constexpr const char* kType = "first_break";
  static std::string doc() { return "Times of the first break and of a fraction of crack elements broken"; }
  static crackle::ParamSpec validParams() {
    crackle::ParamSpec s(doc());
    s.real("fraction", 0.5, "", "fraction of the crack elements whose breaking is timed").above(0).atMost(1);
    return s;
  }
  explicit FirstBreak(const crackle::Params& p) : fraction_(p.real("fraction")) {}

  bool setup(crackle::Model& m, crackle::RunContext&) override {
    elements_ = static_cast<long>(m.cracks.size());
    return elements_ > 0;  // nothing to watch: the monitor drops out of the loop
  }
  void afterStep(crackle::Model& m, crackle::RunContext& ctx) override {
    if (!ctx.broke_this_step) return;
    for (crackle::Index e : *ctx.broke_this_step) {  // t_break: the time the law saw it break
      if (broken_++ == 0) first_ = m.cracks.t_break[e];
      if (reached_ < 0 && static_cast<double>(broken_) >= fraction_ * static_cast<double>(elements_))
        reached_ = m.cracks.t_break[e];
    }
  }
  void finish(crackle::Model&, crackle::RunContext&, nlohmann::json& summary) override {
    summary["first_break"] = {{"broken", broken_},
                              {"elements", elements_},
                              {"fraction", fraction_},
                              {"first_s", broken_ ? first_ : kNaN},
                              {"fraction_reached_s", reached_ >= 0 ? reached_ : kNaN}};
  }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double fraction_, first_ = 0.0, reached_ = -1.0;
  long broken_ = 0, elements_ = 0;
};

}  // namespace

CRACKLE_PLUGIN("first_break", "0.1.0")
void crackle_register(crackle::Registry& r) { r.add<FirstBreak>(); }
