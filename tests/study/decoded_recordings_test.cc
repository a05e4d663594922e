// The study's shared decodings (study/decoded_recordings.h): each recording is
// decoded once however many threads ask for it, and freed after its last use.

#include "study/decoded_recordings.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace wb {
namespace {

DecodedRecordings::Key KeyOf(const std::string& track) {
  DatasetKey key;
  key.track = track;
  key.loops = 1;
  key.seed = 1;
  return {key, 0};
}

TEST(DecodedRecordings, EachRecordingIsDecodedOnceForAllItsCells) {
  std::atomic<int> decodings{0};
  DecodedRecordings recordings({{KeyOf("line"), 8}, {KeyOf("circle"), 8}}, [&](const DecodedRecordings::Key& key) {
    ++decodings;
    DecodedRecording d;
    d.dataset_path = key.first.track;
    return d;
  });
  std::vector<std::thread> threads;
  for (int t = 0; t < 16; ++t) {
    threads.emplace_back([&, t] {
      const DecodedRecordings::Key key = KeyOf(t % 2 ? "line" : "circle");
      EXPECT_EQ(recordings.Acquire(key)->dataset_path, key.first.track);
      recordings.Release(key);
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(decodings.load(), 2);
}

TEST(DecodedRecordings, ARecordingIsFreedAfterItsLastUse) {
  DecodedRecordings recordings({{KeyOf("line"), 2}}, [](const DecodedRecordings::Key&) { return DecodedRecording{}; });
  std::weak_ptr<const DecodedRecording> first = recordings.Acquire(KeyOf("line"));
  recordings.Release(KeyOf("line"));
  EXPECT_FALSE(first.expired());
  recordings.Acquire(KeyOf("line"));
  recordings.Release(KeyOf("line"));
  EXPECT_TRUE(first.expired());
}

TEST(DecodedRecordings, AFailedDecodingFailsEveryCellOfIt) {
  int decodings = 0;
  DecodedRecordings recordings({{KeyOf("line"), 2}}, [&](const DecodedRecordings::Key&) -> DecodedRecording {
    ++decodings;
    throw std::runtime_error("dataset 'line' is truncated");
  });
  EXPECT_THROW(recordings.Acquire(KeyOf("line")), std::runtime_error);
  EXPECT_THROW(recordings.Acquire(KeyOf("line")), std::runtime_error);
  EXPECT_EQ(decodings, 1);
}

}  // namespace
}  // namespace wb
