# CRACKLE_SANITIZE: everything (core, plugins, tests, CLI) built with AddressSanitizer and
# UndefinedBehaviorSanitizer, -O1 -g, so that a report has a usable stack and any UB stops the
# program (-fno-sanitize-recover=all: a report is a failure, not a line in a log).
# CRACKLE_FUZZ: the same build with libFuzzer's coverage hooks (clang only) and the fuzz
# targets of tests/fuzz, so one sanitized build serves the sanitized ctest and the fuzzers.
option(CRACKLE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(CRACKLE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies CRACKLE_SANITIZE)" OFF)
if(CRACKLE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CRACKLE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(CRACKLE_SANITIZE ON)
endif()
if(CRACKLE_SANITIZE)
  set(crackle_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  if(CRACKLE_FUZZ)
    list(APPEND crackle_sanitizers -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${crackle_sanitizers} -g)
  add_link_options(-fsanitize=address,undefined)
  # Replaces the -O3 of CRACKLE_OPT: -O1 keeps the stacks of reports close to the source.
  set(CRACKLE_OPT -O1 -fno-math-errno)
endif()
