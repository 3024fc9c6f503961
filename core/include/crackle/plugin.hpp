#pragma once
// The run-time selection table: every plugin type registers here by kind and name.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "crackle/params.hpp"

namespace crackle {

class StateWriter;
class StateReader;

// Bumped whenever an interface in core/include/crackle changes layout or virtual order (the
// history: docs/architecture.md, "The plugin ABI").
inline constexpr int kAbiVersion = 10;
const char* version();     // crackle's version, "0.1.0"
const char* compilerId();  // compiler and standard library the core was built with

// What a plugin library tells about itself before anything else is called. `abi` first, in
// every version: the rest is read only when it matches.
struct PluginInfo {
  int abi;
  const char* crackle_version;
  const char* compiler;
  const char* name;
  const char* version;
  int optimised;  // built with optimisation (__OPTIMIZE__)
};

// Why a plugin built as `plugin_compiler` (a compilerId() string) cannot be mixed with this
// crackle, and how to rebuild it: another compiler, another standard library or ABI, or the
// standard library's debug mode (-D_GLIBCXX_DEBUG, which changes the containers' layout).
std::string compilerMismatchMessage(const std::string& plugin, const std::string& plugin_compiler);

// Base of every object a plugin makes. Its destructor is defined in the core, so type
// information lives in one place and dynamic_cast works across libraries.
class Object {
 public:
  virtual ~Object();
  const std::string& typeName() const { return type_name_; }
  const std::string& name() const { return instance_name_; }  // e.g. the material name
  void setNames(std::string type, std::string instance);
  // Checkpoint and restart: an object with state that changes as the run goes saves it here
  // (its own members, by name), and reads it back after its setup() has run on the scene's
  // initial state; a restarted run then continues bit for bit. Objects without such state
  // keep the defaults.
  virtual void saveState(StateWriter&) const {}
  virtual void loadState(StateReader&) {}

 private:
  std::string type_name_, instance_name_;
};

struct TypeEntry {
  // First member, so destroyed last: `make` and `params` may hold code of the library.
  std::shared_ptr<void> library_handle;  // keeps the library loaded while objects live
  std::string kind;                      // "bulk_law", "crack_law", "load", "contact", "fluid", ...
  std::string name;                      // the `type:` a scene writes
  std::string doc;
  std::string library;  // file it came from ("<core>" for built-ins)
  ParamSpec params;
  std::function<Object*(const Params&)> make;
};

// The stage after a run that reads the run's events (post-processing), provided by a plugin
// library: the kernel neither knows its entries nor its catalogue format. `block` is the
// scene's `post:` (a null node: the provider's default pipeline).
struct PostRunStage {
  std::shared_ptr<void> library_handle;  // first member: destroyed last
  std::string library;
  // Checks a scene's `post:` with the scene (all errors into diags), before the first step.
  std::function<void(const YAML::Node& block, const std::string& file, Diagnostics& diags)> validate;
  // Post-processes the finished run folder into out_dir; returns summary.json's `post` and
  // sets `clustered` to the number of equivalent events it made (0: none).
  std::function<nlohmann::json(const std::string& run_dir, const YAML::Node& block, const std::string& file,
                               const std::string& out_dir, long& clustered)>
      run;
  // `crackle post --catalog CSV`: reads the catalogue with the column mapping `catalog` (a null
  // node: the default columns), then asks `out_dir()` for the folder (so that a bad catalogue
  // leaves nothing) and post-processes it there by `pipeline`; returns summary.json (the
  // catalogue's counts and `post`). An entry that failed carries `failed: true` in `post`.
  std::function<nlohmann::json(const std::string& csv, const YAML::Node& catalog, const YAML::Node& pipeline,
                               const std::string& file, const std::function<std::string()>& out_dir)>
      catalog;
};

class Registry {
 public:
  // One registry per process, living in libcrackle_core.
  static Registry& instance();

  // Registers T: T::kKind (from its interface), T::kType, T::doc(), T::validParams(),
  // and a constructor T(const Params&).
  template <class T>
  void add() {
    TypeEntry e;
    e.kind = T::kKind;
    e.name = T::kType;
    e.doc = T::doc();
    e.params = T::validParams();
    e.make = [](const Params& p) -> Object* { return new T(p); };
    add(std::move(e));
  }
  // Throws InputError when a type of this kind and name exists, naming both libraries.
  void add(TypeEntry e);

  const TypeEntry* find(const std::string& kind, const std::string& name) const;
  // "unknown bulk_law type 'x' (did you mean 'y'?); known bulk_law types: ...; plugin folders searched: ..."
  std::string unknownTypeMessage(const std::string& kind, const std::string& name) const;
  std::vector<const TypeEntry*> ofKind(const std::string& kind) const;
  const std::vector<TypeEntry>& all() const { return entries_; }

  // The type a scene gets for `kind` when it names none (the event detector of a scene with
  // cracks), declared by the library that provides it; "" when no library declared one. A
  // second declaration for the same kind throws InputError naming both libraries.
  void setDefaultType(const std::string& kind, const std::string& type);
  std::string defaultType(const std::string& kind) const;

  // The post-run stage (one provider; a second throws InputError naming both libraries);
  // nullptr when no library provides one.
  void setPostRunStage(PostRunStage stage);
  const PostRunStage* postRunStage() const { return post_run_.run ? &post_run_ : nullptr; }

  // Makes an object; it keeps its library loaded. Throws InputError for an unknown type,
  // listing the types of that kind and the libraries searched.
  std::shared_ptr<Object> create(const std::string& kind, const std::string& name, const Params& p,
                                 const std::string& instance_name = {}) const;
  template <class Base>
  std::shared_ptr<Base> create(const std::string& name, const Params& p, const std::string& instance_name = {}) const {
    return std::static_pointer_cast<Base>(create(Base::kKind, name, p, instance_name));
  }

  // Set by the plugin loader while a library registers.
  void beginLibrary(std::string file, std::shared_ptr<void> handle);
  void endLibrary();
  void noteSearched(const std::string& dir);
  const std::vector<std::string>& searched() const { return searched_; }
  // Libraries that loaded and registered nothing (an empty crackle_register), named where a
  // type is not found.
  const std::vector<std::string>& emptyLibraries() const { return empty_libraries_; }
  void clear();  // tests

 private:
  std::vector<TypeEntry> entries_;
  std::string current_library_ = "<core>";
  std::shared_ptr<void> current_handle_;
  std::vector<std::string> searched_, empty_libraries_;
  struct DefaultType {
    std::string kind, type, library;
  };
  std::vector<DefaultType> default_types_;
  PostRunStage post_run_;
};

// The folder of a build tree that holds the SDK examples' modules (never installed): loaded by
// default, so that the examples' scenes run from the tree, and not part of what ships (the
// scene reference leaves its types out).
inline constexpr const char* kExamplePluginFolder = "crackle-examples";
bool isExamplePlugin(const TypeEntry& type);

// Loads plugin libraries: from the build or install tree beside the executable
// (../lib/crackle), CRACKLE_PLUGIN_PATH (':'-separated), and directories a scene lists.
class PluginLoader {
 public:
  explicit PluginLoader(Registry& registry = Registry::instance());
  // Loads every plugin library (lib*.so with crackle_plugin_info) in `dir`; a missing dir is skipped.
  void loadDirectory(const std::string& dir);
  // Loads one library. Throws InputError quoting the loader's reason, or naming both ABI numbers.
  void loadLibrary(const std::string& file);
  // The default places: beside the executable (../lib/crackle, and in a build tree the SDK
  // examples' ../lib/crackle-examples), then CRACKLE_PLUGIN_PATH.
  void loadDefault();
  const std::vector<std::string>& loaded() const { return loaded_; }

 private:
  Registry& registry_;
  std::vector<std::string> loaded_;
};

// The running executable ("crackle" when /proc/self/exe cannot be read), and its directory
// (for finding plugins and share/ files; "." then).
std::string executablePath();
std::string executableDir();
// The share folder of the running executable (plotting scripts): executableDir()/../share/crackle.
std::string shareDir();

}  // namespace crackle
