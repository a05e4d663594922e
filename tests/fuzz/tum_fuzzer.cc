// Hostile TUM trajectories (ReadTum).

#include <cstdint>
#include <stdexcept>

#include "io/trajectory.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = wb::fuzz::WriteInputFile(data, size, ".tum");
  try {
    wb::ReadTum(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
