#pragma once
// One place that turns exceptions into messages and exit codes (docs/interface.md).
#include <exception>
#include <functional>
#include <iostream>

#include "crackle/error.hpp"

namespace crackle::cli {

inline int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    if (e.diagnostics().empty()) std::cerr << "crackle: error: " << e.what() << "\n";
    for (const auto& d : e.diagnostics()) std::cerr << d.str() << "\n";
    return 2;
  } catch (const InstabilityError& e) {
    std::cerr << "crackle: error: numerically unstable: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "crackle: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace crackle::cli
