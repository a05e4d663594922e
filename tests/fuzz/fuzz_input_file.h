#pragma once

// The readers under fuzz take paths: each input goes to one file per process.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace wb::fuzz {

inline std::string WriteInputFile(const uint8_t* data, size_t size, const char* suffix) {
  const std::string path = "/tmp/whiskerbench_fuzz_" + std::to_string(::getpid()) + suffix;
  FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) __builtin_trap();  // the harness itself is broken
  if (size > 0 && std::fwrite(data, 1, size, file) != size) __builtin_trap();
  std::fclose(file);
  return path;
}

}  // namespace wb::fuzz
