// Hostile maps (DecodePcd, what `whiskerbench render` reads).

#include <cstdint>
#include <stdexcept>
#include <string>

#include "io/pcd.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    wb::DecodePcd(std::string(reinterpret_cast<const char*>(data), size), "fuzz.pcd");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
