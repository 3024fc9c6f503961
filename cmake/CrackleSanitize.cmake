# CRACKLE_SANITIZE: everything (core, plugins, tests, CLI) built with AddressSanitizer and
# UndefinedBehaviorSanitizer, -O2 -g -fno-omit-frame-pointer, so that a report has a usable stack
# and any UB stops the program (-fno-sanitize-recover=all: a report is a failure, not a line in a
# log). -O2 rather than -O1, as the whole suite runs sanitized in CI (scripts/test.sh).
# CRACKLE_FUZZ: the same build plus the fuzz targets of tests/fuzz (clang only), so one sanitized
# build serves the sanitized ctest and the fuzzers. libFuzzer's coverage hooks go only where the
# fuzzers' inputs are parsed (the kernel library: scene loader, units, .msh pre-check; the
# seismology library: catalogues; CRACKLE_FUZZ_COVERAGE), not into the element loops of the
# physics plugins and the time loop, which guide no fuzzer. Measured on test_hydrofrac: 62 s of
# CPU at -O1 with hooks everywhere, 44 s at -O2 with hooks in the kernel (9 s in Release).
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
  add_compile_options(${crackle_sanitizers} -g)
  add_link_options(-fsanitize=address,undefined)
  # Replaces the -O3 of CRACKLE_OPT: -O2 keeps the stacks of reports close enough to the source.
  set(CRACKLE_OPT -O2 -fno-math-errno)
endif()
set(CRACKLE_FUZZ_COVERAGE "")
if(CRACKLE_FUZZ)
  set(CRACKLE_FUZZ_COVERAGE -fsanitize=fuzzer-no-link)
endif()
