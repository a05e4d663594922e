#pragma once

// The recordings of a study, each decoded once (replay/decoded_recording.h)
// and shared by the threads that replay its cells: the first cell that needs
// one decodes it while the others wait for it, and it is freed after the last
// cell that needs it, so only the recordings being replayed are in memory
// (about 1.5 KB per frame: 40 MB for a 3-loop circle).

#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "replay/decoded_recording.h"
#include "study/dataset_key.h"

namespace wb {

class DecodedRecordings {
 public:
  // A recording with one fault case's front-end options.
  using Key = std::pair<DatasetKey, size_t>;
  using Decode = std::function<DecodedRecording(const Key&)>;

  // `uses`: how many cells will Acquire each key.
  DecodedRecordings(std::map<Key, int> uses, Decode decode) : uses_(std::move(uses)), decode_(std::move(decode)) {}

  // The key's recording, decoded by this call or an earlier one (a failed
  // decoding throws in every call for it).
  std::shared_ptr<const DecodedRecording> Acquire(const Key& key);
  // One use of the key's recording has ended; the last frees it.
  void Release(const Key& key);

 private:
  using Future = std::shared_future<std::shared_ptr<const DecodedRecording>>;
  std::mutex mutex_;
  std::map<Key, int> uses_;
  std::map<Key, Future> decoded_;
  Decode decode_;
};

}  // namespace wb
