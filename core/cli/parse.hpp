#pragma once
// Command-line parsing shared by the sub-commands: options plus one positional argument.
#include <boost/program_options.hpp>
#include <iostream>
#include <string>

#include "crackle/error.hpp"

namespace crackle::cli {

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
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return false;
  }
  return true;
}

}  // namespace crackle::cli
