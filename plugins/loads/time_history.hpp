#pragma once
// A load's amplitude against time: a factor multiplying the load's value.
#include <vector>

#include "crackle/params.hpp"

namespace crackle::loads {

class TimeHistory {
 public:
  static ParamSpec spec();
  TimeHistory() = default;
  explicit TimeHistory(const Params& p);  // the `history:` block
  double operator()(double t) const;

 private:
  enum class Shape { Constant, Ramp, HalfSine, Ricker, Table } shape_ = Shape::Constant;
  double start_ = 0, rise_ = 0, duration_ = 0, frequency_ = 0;
  std::vector<double> times_, values_;
};

}  // namespace crackle::loads
