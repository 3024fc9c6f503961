#include <boost/program_options.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "crackle/params_doc.hpp"
#include "crackle/plugin.hpp"
#include "errors.hpp"

namespace po = boost::program_options;

namespace crackle::cli {

int cmdPlugins(int argc, char** argv) {
  return guarded([&] {
    std::string name;
    po::options_description opts("crackle plugins [NAME] [--json]");
    opts.add_options()("help,h", "this help")("json", "machine-readable output");
    po::options_description hidden;
    hidden.add_options()("name", po::value(&name));
    po::options_description all;
    all.add(opts).add(hidden);
    po::positional_options_description pos;
    pos.add("name", 1);
    po::variables_map vm;
    try {
      po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
      po::notify(vm);
    } catch (const po::error& e) {
      throw InputError(Place{"crackle plugins"}, e.what());
    }
    if (vm.count("help")) {
      std::cout << opts << "\n";
      return 0;
    }
    Registry& reg = Registry::instance();
    PluginLoader loader(reg);
    loader.loadDefault();
    std::vector<const TypeEntry*> shown;
    for (const auto& e : reg.all())
      if (name.empty() || e.name == name) shown.push_back(&e);
    if (!name.empty() && shown.empty()) {
      std::vector<std::string> names;
      for (const auto& e : reg.all()) names.push_back(e.name);
      const std::string near = didYouMean(name, names);
      throw InputError(Place{"crackle plugins"}, "no plugin type '" + name + "'" +
                                                     (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    if (vm.count("json")) {
      nlohmann::json out;
      out["crackle_version"] = version();
      out["abi"] = kAbiVersion;
      out["libraries"] = loader.loaded();
      out["searched"] = reg.searched();
      out["plugins"] = nlohmann::json::array();
      for (const auto* e : shown)
        out["plugins"].push_back(
            {{"name", e->name}, {"kind", e->kind}, {"doc", e->doc}, {"library", e->library}, {"params", toJson(e->params)}});
      std::cout << out.dump(2) << "\n";
      return 0;
    }
    for (const auto* e : shown) {
      std::cout << e->name << "  [" << e->kind << "]  (" << e->library << ")\n  " << e->doc << "\n";
      std::cout << toText(e->params, 4) << "\n";
    }
    if (shown.empty()) std::cout << "no plugins found; searched: " << reg.searched().size() << " folders\n";
    return 0;
  });
}

}  // namespace crackle::cli
