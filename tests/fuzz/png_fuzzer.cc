// Hostile golden images (ReadPng).

#include <cstdint>
#include <stdexcept>

#include "golden/png_io.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = wb::fuzz::WriteInputFile(data, size, ".png");
  try {
    wb::ReadPng(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
