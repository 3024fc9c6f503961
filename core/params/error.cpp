#include "crackle/error.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace crackle {

std::string Place::str() const {
  if (line <= 0) return file;
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on ":" + std::to_string(...).
  std::string s = file;
  s += ':';
  s += std::to_string(line);
  if (column > 0) {
    s += ':';
    s += std::to_string(column);
  }
  return s;
}

std::string Diagnostic::str() const {
  const std::string where = place.str();
  return where.empty() ? "error: " + message : where + ": error: " + message;
}

namespace {
std::string joined(const std::vector<Diagnostic>& diagnostics) {
  std::string s;
  for (const Diagnostic& d : diagnostics) {
    if (!s.empty()) s += '\n';
    s += d.str();
  }
  return s;
}
}  // namespace

void Diagnostics::error(Place place, std::string message) { list_.push_back({std::move(place), std::move(message)}); }

void Diagnostics::insert(std::size_t index, const std::vector<Diagnostic>& diagnostics) {
  list_.insert(list_.begin() + static_cast<std::ptrdiff_t>(std::min(index, list_.size())), diagnostics.begin(),
               diagnostics.end());
}

std::string Diagnostics::str() const { return joined(list_); }

void Diagnostics::throwIfAny() const {
  if (!list_.empty()) throw InputError(list_);
}

// A message without a place keeps its text as what(), so that callers may prefix it.
InputError::InputError(const std::string& message)
    : std::runtime_error(message), diagnostics_{Diagnostic{Place{}, message}} {}

InputError::InputError(Place place, const std::string& message)
    : std::runtime_error(Diagnostic{place, message}.str()), diagnostics_{Diagnostic{std::move(place), message}} {}

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joined(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::~InputError() = default;

InstabilityError::InstabilityError(const std::string& message) : std::runtime_error(message) {}

InstabilityError::~InstabilityError() = default;

}  // namespace crackle
