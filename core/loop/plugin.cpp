// Registry (run-time selection table) and the Boost.DLL plugin loader.
#include "crackle/plugin.hpp"

#include <elf.h>
#include <algorithm>
#include <boost/dll/shared_library.hpp>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <vector>

#include "crackle/bulk_law.hpp"
#include "crackle/compiler_id.hpp"
#include "crackle/crack_law.hpp"
#include "crackle/process.hpp"
#include "crackle/version.hpp"

namespace crackle {

const char* version() { return CRACKLE_VERSION_STRING; }
const char* compilerId() { return CRACKLE_COMPILER_ID; }

std::string compilerMismatchMessage(const std::string& plugin, const std::string& plugin_compiler) {
  const std::string core = compilerId();
  std::string msg = "plugin '" + plugin + "' was built with " + plugin_compiler + ", crackle with " + core + ": ";
  const auto family = [](const std::string& id) { return id.substr(0, id.find(' ')); };
  const bool debug = plugin_compiler.find(" debug-mode") != std::string::npos;
  if (debug != (core.find(" debug-mode") != std::string::npos))
    return msg +
           (debug ? "the plugin was built with -D_GLIBCXX_DEBUG, " : "crackle was built with -D_GLIBCXX_DEBUG, ") +
           "the standard library's debug mode, which changes the layout of the containers crackle and its plugins "
           "share: rebuild the plugin without it (-D_GLIBCXX_ASSERTIONS keeps the checks, not the layout change)";
  if (family(plugin_compiler) != family(core))
    return msg +
           "C++ plugins must use the compiler crackle was built with: configure the plugin with "
           "-DCMAKE_CXX_COMPILER=" CRACKLE_CXX_COMPILER " (a fresh build folder)";
  return msg +
         "the standard library or its ABI differs (-D_GLIBCXX_USE_CXX11_ABI, libc++ against libstdc++): "
         "rebuild the plugin with crackle's compiler and its default standard library";
}

Object::~Object() = default;
void Object::setNames(std::string type, std::string instance) {
  type_name_ = std::move(type);
  instance_name_ = std::move(instance);
}
// Out-of-line destructors: the type information of each interface lives in the core.
BulkLaw::~BulkLaw() = default;
CrackLaw::~CrackLaw() = default;
Process::~Process() = default;
Load::~Load() = default;
Contact::~Contact() = default;
FluidDriver::~FluidDriver() = default;
EventDetector::~EventDetector() = default;
Monitor::~Monitor() = default;

Registry& Registry::instance() {
  static Registry registry;
  return registry;
}

void Registry::add(TypeEntry e) {
  e.library = current_library_;
  e.library_handle = current_handle_;
  if (const TypeEntry* old = find(e.kind, e.name)) {
    throw InputError("two " + e.kind + " types named '" + e.name + "': one in " + old->library + ", one in " +
                     e.library);
  }
  entries_.push_back(std::move(e));
}

const TypeEntry* Registry::find(const std::string& kind, const std::string& name) const {
  for (const auto& e : entries_)
    if (e.kind == kind && e.name == name) return &e;
  return nullptr;
}

std::string Registry::unknownTypeMessage(const std::string& kind, const std::string& name) const {
  std::vector<std::string> names;
  for (const auto* t : ofKind(kind)) names.push_back(t->name);
  std::ostringstream msg;
  msg << "unknown " << kind << " type '" << name << "'";
  if (auto near = didYouMean(name, names); !near.empty()) msg << " (did you mean '" << near << "'?)";
  msg << "; known " << kind << " types: ";
  if (names.empty()) msg << "none";
  for (size_t i = 0; i < names.size(); ++i) msg << (i ? ", " : "") << names[i];
  msg << "; plugin folders searched: ";
  if (searched_.empty()) msg << "none";
  for (size_t i = 0; i < searched_.size(); ++i) msg << (i ? ", " : "") << searched_[i];
  for (const std::string& lib : empty_libraries_)
    msg << "; " << lib << " loaded but registered no type: is its crackle_register empty?";
  return msg.str();
}

std::vector<const TypeEntry*> Registry::ofKind(const std::string& kind) const {
  std::vector<const TypeEntry*> out;
  for (const auto& e : entries_)
    if (e.kind == kind) out.push_back(&e);
  return out;
}

std::shared_ptr<Object> Registry::create(const std::string& kind, const std::string& name, const Params& p,
                                         const std::string& instance_name) const {
  const TypeEntry* e = find(kind, name);
  if (!e) throw InputError(p.where(), unknownTypeMessage(kind, name));
  // The deleter is made here, in the core, and holds the library: the object's code stays
  // loaded until the object is gone.
  std::shared_ptr<void> handle = e->library_handle;
  Object* raw = e->make(p);
  raw->setNames(name, instance_name);
  return std::shared_ptr<Object>(raw, [handle](Object* o) mutable {
    delete o;
    handle.reset();
  });
}

void Registry::setDefaultType(const std::string& kind, const std::string& type) {
  for (const DefaultType& d : default_types_)
    if (d.kind == kind)
      throw InputError("two default " + kind + " types: '" + d.type + "' from " + d.library + ", '" + type + "' from " +
                       current_library_);
  default_types_.push_back({kind, type, current_library_});
}

std::string Registry::defaultType(const std::string& kind) const {
  for (const DefaultType& d : default_types_)
    if (d.kind == kind) return d.type;
  return {};
}

void Registry::setPostRunStage(PostRunStage stage) {
  if (post_run_.run)
    throw InputError("two post-processing stages: one from " + post_run_.library + ", one from " + current_library_);
  stage.library = current_library_;
  stage.library_handle = current_handle_;
  post_run_ = std::move(stage);
}

void Registry::beginLibrary(std::string file, std::shared_ptr<void> handle) {
  current_library_ = std::move(file);
  current_handle_ = std::move(handle);
}
namespace {
// Libraries whose types a registry holds: a library registers once per process, whichever
// loader asks for it.
std::map<const Registry*, std::vector<std::string>>& registeredLibraries() {
  static std::map<const Registry*, std::vector<std::string>> libs;
  return libs;
}
bool registered(const Registry& r, const std::string& file) {
  const auto& v = registeredLibraries()[&r];
  return std::find(v.begin(), v.end(), file) != v.end();
}
}  // namespace

void Registry::endLibrary() {
  if (current_library_ != "<core>" && !registered(*this, current_library_)) {
    registeredLibraries()[this].push_back(current_library_);
    const auto from = [&](const auto& x) { return x.library == current_library_; };
    if (std::none_of(entries_.begin(), entries_.end(), from) &&
        std::none_of(default_types_.begin(), default_types_.end(), from) && post_run_.library != current_library_)
      empty_libraries_.push_back(current_library_);
  }
  current_library_ = "<core>";
  current_handle_.reset();
}
void Registry::noteSearched(const std::string& dir) {
  if (std::find(searched_.begin(), searched_.end(), dir) == searched_.end()) searched_.push_back(dir);
}
void Registry::clear() {
  entries_.clear();
  default_types_.clear();
  post_run_ = PostRunStage{};
  searched_.clear();
  registeredLibraries()[this].clear();
}

std::string executablePath() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("crackle") : p.string();
}

std::string executableDir() {
  const std::filesystem::path p = executablePath();
  return p.has_parent_path() ? p.parent_path().string() : ".";
}

std::string shareDir() {
  return (std::filesystem::path(executableDir()) / ".." / "share" / "crackle").lexically_normal().string();
}

namespace {

// dlopen maps a library's segments as its headers describe them: a file shorter than they say
// (a copy cut off, a build still writing) is mapped past its end, and touching that is SIGBUS,
// not an error. So the headers are read first and each part they name must lie in the file.
void checkElfFile(const std::string& file) {
  const auto refuse = [&](const std::string& why) {
    throw InputError(Place{file}, "not a loadable plugin library: " + why);
  };
  std::ifstream in(file, std::ios::binary);
  if (!in) refuse(std::string("cannot open it: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  const auto read = [&](std::uint64_t offset, void* out, std::size_t bytes) {
    in.seekg(static_cast<std::streamoff>(offset));
    return static_cast<bool>(in.read(static_cast<char*>(out), static_cast<std::streamsize>(bytes)));
  };
  // Parts named by offset and length, checked without overflow.
  const auto inside = [&](std::uint64_t offset, std::uint64_t bytes) {
    return offset <= size && bytes <= size - offset;
  };
  Elf64_Ehdr eh{};
  if (size < sizeof eh || !read(0, &eh, sizeof eh) || std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0)
    refuse("no ELF header (" + std::to_string(size) + " bytes)");
  if (eh.e_ident[EI_CLASS] != ELFCLASS64 || eh.e_ident[EI_DATA] != ELFDATA2LSB || eh.e_type != ET_DYN)
    refuse("not a 64-bit little-endian shared library");
  const std::string cut = " lies past the file's end (" + std::to_string(size) + " bytes): the file is truncated";
  if (eh.e_phentsize != sizeof(Elf64_Phdr) || !inside(eh.e_phoff, std::uint64_t{eh.e_phnum} * sizeof(Elf64_Phdr)))
    refuse("its program header table" + cut);
  if (eh.e_shnum > 0 &&
      (eh.e_shentsize != sizeof(Elf64_Shdr) || !inside(eh.e_shoff, std::uint64_t{eh.e_shnum} * sizeof(Elf64_Shdr))))
    refuse("its section header table" + cut);
  for (unsigned k = 0; k < eh.e_phnum; ++k) {
    Elf64_Phdr ph{};
    if (!read(eh.e_phoff + std::uint64_t{k} * sizeof ph, &ph, sizeof ph))
      refuse("cannot read program header " + std::to_string(k));
    if (ph.p_type == PT_NULL || inside(ph.p_offset, ph.p_filesz)) continue;
    // A segment no file could hold (beyond 2^47 bytes, or an end past 2^64) is a damaged header,
    // not a copy cut short.
    constexpr std::uint64_t kLargest = std::uint64_t{1} << 47;
    if (ph.p_offset > kLargest || ph.p_filesz > kLargest)
      refuse("program header " + std::to_string(k) + " is corrupt (a segment of " + std::to_string(ph.p_filesz) +
             " bytes at byte " + std::to_string(ph.p_offset) + ", larger than any file): the file is damaged");
    refuse("segment " + std::to_string(k) + " (bytes " + std::to_string(ph.p_offset) + " to " +
           std::to_string(ph.p_offset + ph.p_filesz) + ")" + cut);
  }
  // A library that is no crackle plugin is refused before dlopen runs its constructors: its
  // dynamic symbol table (from the section headers) must define both entry points. A library
  // without section headers is left to the check after loading.
  if (eh.e_shnum == 0) return;
  std::vector<Elf64_Shdr> sections(eh.e_shnum);
  if (!read(eh.e_shoff, sections.data(), sections.size() * sizeof(Elf64_Shdr)))
    refuse("cannot read its section headers");
  bool info = false, reg = false;
  for (const Elf64_Shdr& sh : sections) {
    if (sh.sh_type != SHT_DYNSYM || sh.sh_entsize != sizeof(Elf64_Sym) || sh.sh_link >= sections.size()) continue;
    const Elf64_Shdr& strings = sections[sh.sh_link];
    if (!inside(sh.sh_offset, sh.sh_size) || !inside(strings.sh_offset, strings.sh_size))
      refuse("its dynamic symbol table" + cut);
    std::string names(strings.sh_size, '\0');
    if (!read(strings.sh_offset, names.data(), names.size())) refuse("cannot read its symbol names");
    for (std::uint64_t k = 0; k < sh.sh_size / sizeof(Elf64_Sym); ++k) {
      Elf64_Sym sym{};
      if (!read(sh.sh_offset + k * sizeof sym, &sym, sizeof sym)) refuse("cannot read its symbol table");
      if (sym.st_shndx == SHN_UNDEF || sym.st_name >= names.size()) continue;
      const char* name = names.c_str() + sym.st_name;
      info |= std::strcmp(name, "crackle_plugin_info") == 0;
      reg |= std::strcmp(name, "crackle_plugin_register") == 0;
    }
  }
  if (!info || !reg)
    throw InputError(Place{file},
                     "not a crackle plugin: it exports no crackle_plugin_info/crackle_plugin_register (build it "
                     "with crackle_add_plugin and CRACKLE_PLUGIN); it was not loaded, so none of its code ran");
}

}  // namespace

PluginLoader::PluginLoader(Registry& registry) : registry_(registry) {}

void PluginLoader::loadLibrary(const std::string& file) {
  namespace fs = std::filesystem;
  const std::string canonical = fs::weakly_canonical(file).string();
  if (registered(registry_, canonical)) {
    if (std::find(loaded_.begin(), loaded_.end(), canonical) == loaded_.end()) loaded_.push_back(canonical);
    return;
  }
  checkElfFile(canonical);
  auto lib = std::make_shared<boost::dll::shared_library>();
  try {
    lib->load(canonical, boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    // Boost's message carries the dynamic loader's reason (missing symbol, wrong ELF, ...).
    throw InputError(Place{canonical}, std::string("cannot load plugin library: ") + e.what());
  }
  if (!lib->has("crackle_plugin_info") || !lib->has("crackle_plugin_register")) {
    throw InputError(Place{canonical},
                     "not a crackle plugin: it exports no crackle_plugin_info/crackle_plugin_register "
                     "(build it with crackle_add_plugin and CRACKLE_PLUGIN)");
  }
  using InfoFn = const PluginInfo*();
  using RegisterFn = void(Registry&);
  const PluginInfo* info = lib->get_alias<InfoFn>("crackle_plugin_info")();
  if (info->abi != kAbiVersion) {
    std::ostringstream msg;
    msg << "plugin '" << info->name << "' was built for plugin ABI " << info->abi << " (crackle "
        << info->crackle_version << "), but this crackle " << version() << " has ABI " << kAbiVersion
        << ": rebuild the plugin against this crackle";
    throw InputError(Place{canonical}, msg.str());
  }
  if (std::string(info->compiler) != compilerId())
    throw InputError(Place{canonical}, compilerMismatchMessage(info->name, info->compiler));
  if (!info->optimised)
    std::cerr << canonical << ": warning: plugin '" << info->name
              << "' was built without optimisation: its element loops run several times slower (5.5 times "
                 "measured on a crack law); build it with -DCMAKE_BUILD_TYPE=Release (crackle_add_plugin's "
                 "default when none is given)\n";
  auto fn = lib->get_alias<RegisterFn>("crackle_plugin_register");
  registry_.beginLibrary(canonical, lib);
  try {
    fn(registry_);
  } catch (...) {
    registry_.beginLibrary("<core>", nullptr);  // not marked as registered
    throw;
  }
  registry_.endLibrary();
  const auto& empty = registry_.emptyLibraries();
  if (std::find(empty.begin(), empty.end(), canonical) != empty.end())
    std::cerr << canonical << ": warning: loaded but registered no type: is its crackle_register empty?\n";
  loaded_.push_back(canonical);
}

void PluginLoader::loadDirectory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (dir.empty()) return;
  registry_.noteSearched(dir);
  if (!fs::is_directory(dir, ec)) return;
  // A folder that is there but cannot be listed hides its plugins: the scene would then fail
  // with an unknown type far from the cause.
  std::vector<fs::path> libs;
  fs::directory_iterator it(dir, ec), end;
  for (std::error_code entry_ec; !ec && it != end; it.increment(ec))  // a dangling link is no library: skipped
    if (it->is_regular_file(entry_ec) && it->path().extension() == ".so") libs.push_back(it->path());
  if (ec) throw InputError(Place{dir}, "cannot read the plugin folder: " + ec.message());
  std::sort(libs.begin(), libs.end());  // a fixed order: duplicate-type errors are reproducible
  for (const auto& p : libs) loadLibrary(p.string());
}

bool isExamplePlugin(const TypeEntry& type) {
  return std::filesystem::path(type.library).parent_path().filename() == kExamplePluginFolder;
}

void PluginLoader::loadDefault() {
  namespace fs = std::filesystem;
  const fs::path exe = executableDir();
  // Build tree and install tree share the layout bin/ + lib/crackle/.
  for (const fs::path& candidate :
       {exe / ".." / "lib" / "crackle", exe / ".." / "lib64" / "crackle", exe / ".." / "lib" / kExamplePluginFolder}) {
    std::error_code ec;
    if (fs::is_directory(candidate, ec)) loadDirectory(fs::weakly_canonical(candidate).string());
  }
  if (const char* env = std::getenv("CRACKLE_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string dir;
    while (std::getline(ss, dir, ':'))
      if (!dir.empty()) loadDirectory(dir);
  }
}

}  // namespace crackle
