#include "time_history.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crackle::loads {

ParamSpec TimeHistory::spec() {
  ParamSpec s("amplitude factor against time");
  s.choice("shape", "constant", {"constant", "ramp", "half_sine", "ricker", "table"},
           "constant: 1 from `start`; ramp: 0 to 1 over `rise`; half_sine: sin pulse of `duration`; "
           "ricker: Ricker wavelet of peak `frequency` centred at start + 1/frequency; table: "
           "piecewise linear through (times, values)");
  s.real("start", 0, "s", "time the history begins").atLeast(0);
  s.real("rise", 0, "s", "ramp: rise time").atLeast(0);
  s.real("duration", 0, "s", "half_sine: pulse length").atLeast(0);
  s.real("frequency", 0, "Hz", "ricker: peak frequency").atLeast(0);
  s.realList("times", {}, "s", "table: times, increasing");
  s.realList("values", {}, "", "table: factors at `times`");
  return s;
}

TimeHistory::TimeHistory(const Params& p)
    : start_(p.real("start")),
      rise_(p.real("rise")),
      duration_(p.real("duration")),
      frequency_(p.real("frequency")),
      times_(p.realList("times")),
      values_(p.realList("values")) {
  const std::string& s = p.string("shape");
  shape_ = s == "ramp"        ? Shape::Ramp
           : s == "half_sine" ? Shape::HalfSine
           : s == "ricker"    ? Shape::Ricker
           : s == "table"     ? Shape::Table
                              : Shape::Constant;
  if (shape_ == Shape::HalfSine && !(duration_ > 0))
    throw InputError(p.place("duration"), "a half_sine history needs a positive 'duration'");
  if (shape_ == Shape::Ricker && !(frequency_ > 0))
    throw InputError(p.place("frequency"), "a ricker history needs a positive 'frequency'");
  if (shape_ == Shape::Table) {
    if (times_.size() != values_.size() || times_.empty())
      throw InputError(p.place("times"), "a table history needs 'times' and 'values' of one length");
    if (!std::is_sorted(times_.begin(), times_.end())) throw InputError(p.place("times"), "'times' must increase");
  }
}

double TimeHistory::operator()(double t) const {
  const double tau = t - start_;
  switch (shape_) {
    case Shape::Constant: return tau >= 0 ? 1.0 : 0.0;
    case Shape::Ramp: return tau <= 0 ? 0.0 : rise_ <= 0 || tau >= rise_ ? 1.0 : tau / rise_;
    case Shape::HalfSine: return tau <= 0 || tau >= duration_ ? 0.0 : std::sin(std::numbers::pi * tau / duration_);
    case Shape::Ricker: {
      const double a = std::numbers::pi * frequency_ * (tau - 1.0 / frequency_);
      return tau < 0 ? 0.0 : (1 - 2 * a * a) * std::exp(-a * a);
    }
    case Shape::Table: {
      if (t <= times_.front()) return values_.front();
      if (t >= times_.back()) return values_.back();
      const auto it = std::upper_bound(times_.begin(), times_.end(), t);
      const size_t i = static_cast<size_t>(it - times_.begin());
      const double w = (t - times_[i - 1]) / (times_[i] - times_[i - 1]);
      return values_[i - 1] + w * (values_[i] - values_[i - 1]);
    }
  }
  return 0.0;
}

}  // namespace crackle::loads
