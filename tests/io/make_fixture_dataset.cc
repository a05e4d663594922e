// Writes a synthetic dataset with DatasetWriter, for the independent-reader
// check (tests/node/read_dataset.mjs) that ctest runs on it.
//
// Usage: make_fixture_dataset <out.mcap> [frames] [none|zstd|lz4]

#include <cstdio>
#include <exception>
#include <string>

#include "io/dataset_writer.h"
#include "tests/io/synthetic_dataset.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::fprintf(stderr, "usage: %s <out.mcap> [frames, default 300] [none|zstd|lz4, default zstd]\n",
                 argv[0]);
    return 2;
  }
  try {
    // 300 frames are about 1.5 MiB of uncompressed records, so the file has more than one chunk.
    const int frames = argc >= 3 ? std::stoi(argv[2]) : 300;
    const std::string compression = argc == 4 ? argv[3] : "zstd";
    wb::DatasetWriter writer(argv[1], wb::testing::MakeSyntheticDatasetInfo(),
                             compression == "none" ? "" : compression);
    for (int k = 0; k < frames; ++k) writer.Write(wb::testing::MakeSyntheticFrame(k));
    writer.Close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_fixture_dataset: %s\n", e.what());
    return 1;
  }
  return 0;
}
