// Hostile datasets: the MCAP container and every message a dataset holds.
// A rejection is a std::runtime_error (file and offset in the message); a
// crash, hang, sanitizer report or runaway allocation is a bug.

#include <cstdint>
#include <stdexcept>

#include "io/dataset_reader.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = wb::fuzz::WriteInputFile(data, size, ".mcap");
  try {
    const wb::DatasetReader reader(path);
    reader.ForEachFrame([](const wb::SimFrame&) {});
  } catch (const std::runtime_error&) {
  }
  return 0;
}
