#pragma once
// The compiler and C++ standard library identity a binary was built with, from the compiler's
// own macros, so that the kernel and a plugin built elsewhere (against an installed crackle)
// compute the same string when, and only when, their objects can be mixed: the compiler family
// and major version, the standard library and its ABI (libstdc++'s dual ABI, libc++'s version).
#include <cstddef>  // defines __GLIBCXX__ / _LIBCPP_VERSION

#define CRACKLE_STRINGIFY_(x) #x
#define CRACKLE_STRINGIFY(x) CRACKLE_STRINGIFY_(x)

#if defined(__clang__)
#define CRACKLE_COMPILER_FAMILY "clang-" CRACKLE_STRINGIFY(__clang_major__)
#elif defined(__GNUC__)
#define CRACKLE_COMPILER_FAMILY "gcc-" CRACKLE_STRINGIFY(__GNUC__)
#else
#define CRACKLE_COMPILER_FAMILY "other"
#endif

#if defined(_LIBCPP_VERSION)
#define CRACKLE_STDLIB "libc++-abi" CRACKLE_STRINGIFY(_LIBCPP_ABI_VERSION)
#elif defined(__GLIBCXX__)
#define CRACKLE_STDLIB "libstdc++-cxx11abi" CRACKLE_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)
#else
#define CRACKLE_STDLIB "other"
#endif

// libstdc++'s debug mode changes the layout of the containers that cross the plugin interface.
#if defined(_GLIBCXX_DEBUG)
#define CRACKLE_STDLIB_MODE " debug-mode"
#else
#define CRACKLE_STDLIB_MODE ""
#endif

// e.g. "gcc-12 libstdc++-cxx11abi1"
#define CRACKLE_COMPILER_ID CRACKLE_COMPILER_FAMILY " " CRACKLE_STDLIB CRACKLE_STDLIB_MODE
