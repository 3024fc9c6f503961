#pragma once
// Command-line parsing shared by the sub-commands: options plus one positional argument.
#include <boost/program_options.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "crackle/error.hpp"

namespace crackle::cli {

// --threads N (run, sweep; bench takes it several times): 0 is "all cores", and a count beyond
// kMaxThreads is a typo, not a machine: OpenMP would try to start every one of them.
inline constexpr int kMaxThreads = 4096;
inline void checkThreadCounts(const boost::program_options::variables_map& vm, const std::string& command) {
  if (!vm.count("threads")) return;
  const boost::any& value = vm["threads"].value();
  const int* first = boost::any_cast<int>(&value);
  const int* last = first ? first + 1 : nullptr;
  if (const auto* all = boost::any_cast<std::vector<int>>(&value)) first = all->data(), last = first + all->size();
  for (const int* it = first; it != last; ++it)
    if (const int n = *it; n < 0 || n > kMaxThreads) {
      // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "..." + std::to_string(...).
      std::string message = "--threads ";
      message += std::to_string(n);
      message += ": the thread count must be 0 (all cores) to ";
      message += std::to_string(kMaxThreads);
      throw InputError(Place{command}, message);
    }
}

// Parses argv against `opts` and one optional positional argument (stored in `positional`).
// A usage error is an InputError (exit 2) naming `command`. Returns false when --help was
// asked for (and printed).
inline bool parseCommandLine(int argc, char** argv, const boost::program_options::options_description& opts,
                             std::string& positional, const std::string& command,
                             boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  po::options_description hidden;
  hidden.add_options()("positional", po::value(&positional));
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add("positional", 1);
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(Place{command}, e.what());
  }
  checkThreadCounts(vm, command);
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return false;
  }
  return true;
}

}  // namespace crackle::cli
