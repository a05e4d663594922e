#include "study/decoded_recordings.h"

#include <stdexcept>

namespace wb {

std::shared_ptr<const DecodedRecording> DecodedRecordings::Acquire(const Key& key) {
  std::promise<std::shared_ptr<const DecodedRecording>> promise;
  Future future;
  bool decode_here = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!uses_.count(key)) throw std::logic_error("DecodedRecordings: no use planned for " + DatasetFileName(key.first));
    const auto found = decoded_.find(key);
    decode_here = found == decoded_.end();
    future = decode_here ? decoded_.emplace(key, promise.get_future().share()).first->second : found->second;
  }
  if (decode_here) {
    try {
      promise.set_value(std::make_shared<const DecodedRecording>(decode_(key)));
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }
  return future.get();
}

void DecodedRecordings::Release(const Key& key) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (--uses_.at(key) == 0) decoded_.erase(key);
}

}  // namespace wb
