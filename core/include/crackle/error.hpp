#pragma once
// Errors and diagnostics. Exit codes follow docs/interface: 2 bad input, 3 unstable, 1 other.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace crackle {

// Where something was written: file and 1-based line/column (0 = unknown).
struct Place {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "FILE:LINE:COLUMN" (or "FILE" when the line is unknown)
};

struct Diagnostic {
  Place place;
  std::string message;
  std::string str() const;  // "FILE:LINE:COLUMN: error: MESSAGE"
};

// Collects every error of a file so that the user sees them together.
class Diagnostics {
 public:
  void error(Place place, std::string message);
  // Errors placed before the one at `index` (a cause reported before what it caused).
  void insert(std::size_t index, const std::vector<Diagnostic>& diagnostics);
  bool empty() const { return list_.empty(); }
  const std::vector<Diagnostic>& list() const { return list_; }
  std::string str() const;  // one line per diagnostic
  // Throws InputError holding every diagnostic collected so far, if any.
  void throwIfAny() const;

 private:
  std::vector<Diagnostic> list_;
};

// Bad input: scene, catalogue, usage or plugin. Exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message);
  InputError(Place place, const std::string& message);
  explicit InputError(std::vector<Diagnostic> diagnostics);
  ~InputError() override;
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// The simulation became numerically unstable (NaN, inverted element). Exit status 3.
class InstabilityError : public std::runtime_error {
 public:
  explicit InstabilityError(const std::string& message);
  ~InstabilityError() override;
};

}  // namespace crackle
