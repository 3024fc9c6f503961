#pragma once
// Include in exactly one source file of a plugin library:
//
//   #include "crackle/plugin_export.hpp"
//   CRACKLE_PLUGIN("crackle_elastic", "0.1.0")
//   void crackle_register(crackle::Registry& r) { r.add<NeoHookean>(); }
//
// It exports the two entry points the loader looks for: crackle_plugin_info (read first, to
// refuse an ABI mismatch) and crackle_plugin_register. Nothing relies on static registrars.
#ifndef BOOST_DLL_USE_STD_FS
#define BOOST_DLL_USE_STD_FS
#endif
#include <boost/dll/alias.hpp>

#include "crackle/compiler_id.hpp"
#include "crackle/plugin.hpp"
#include "crackle/version.hpp"

// The ABI, crackle version and compiler identity of the headers the plugin is compiled with:
// nothing the plugin's build must define, so a plugin built against an installed crackle with
// the same compiler loads. (A test overrides CRACKLE_PLUGIN_ABI to build a mismatch.)
#ifndef CRACKLE_PLUGIN_ABI
#define CRACKLE_PLUGIN_ABI ::crackle::kAbiVersion
#endif

#ifdef __OPTIMIZE__
#define CRACKLE_PLUGIN_OPTIMISED 1
#else
#define CRACKLE_PLUGIN_OPTIMISED 0
#endif

void crackle_register(crackle::Registry& registry);

#define CRACKLE_PLUGIN(NAME, VERSION)                                                                              \
  namespace crackle_plugin_entry {                                                                                 \
  const ::crackle::PluginInfo* info() {                                                                            \
    static const ::crackle::PluginInfo i{                                                                          \
        CRACKLE_PLUGIN_ABI, CRACKLE_VERSION_STRING, CRACKLE_COMPILER_ID, NAME, VERSION, CRACKLE_PLUGIN_OPTIMISED}; \
    return &i;                                                                                                     \
  }                                                                                                                \
  void reg(::crackle::Registry& r) { crackle_register(r); }                                                        \
  }                                                                                                                \
  BOOST_DLL_ALIAS(crackle_plugin_entry::info, crackle_plugin_info)                                                 \
  BOOST_DLL_ALIAS(crackle_plugin_entry::reg, crackle_plugin_register)
