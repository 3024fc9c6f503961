// The checkpoint reader of `crackle run --restart` (verifyCheckpoint, core/src/checkpoint.cpp),
// which reads every dataset and attribute of the file before a restart touches anything: any
// file is a checkpoint that crackle wrote as it is, or an InputError naming it. The input is the
// checkpoint.h5 of a folder with nothing else in it (the files it appends to are missing).
#include <cstdint>

#include "crackle/checkpoint.hpp"
#include "crackle/error.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = crackle::fuzz::writeInput(data, size, "checkpoint.h5");
  try {
    crackle::verifyCheckpoint(path, crackle::fuzz::scratchDir().string());
  } catch (const crackle::InputError&) {
  }
  return 0;
}
