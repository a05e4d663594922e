// A recording decoded once for every unit and replayed with one
// configuration's mask gives the same bytes as a replay of the file with that
// configuration: what lets a study decode each recording once.

#include "replay/decoded_recording.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "common/file_util.h"
#include "replay/replay_run.h"
#include "tests/replay/line_recording.h"

namespace wb {
namespace {

// The first 30 s of the line track: contacts with two boxes.
const std::string& LineDataset() {
  static const std::string path = RecordLineTrack("decoded_line.mcap", 30.0);
  return path;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// result.json without the dataset's path, which names the file either way.
std::string ResultWithoutPath(const std::string& run_dir) {
  nlohmann::json result = nlohmann::json::parse(ReadAll(run_dir + "/result.json"));
  result["dataset"].erase("path");
  return result.dump();
}

void ExpectSameRuns(const std::string& from_file, const std::string& from_decoded) {
  EXPECT_EQ(ReadAll(from_file + "/estimate.tum"), ReadAll(from_decoded + "/estimate.tum"));
  EXPECT_EQ(ReadAll(from_file + "/map.pcd"), ReadAll(from_decoded + "/map.pcd"));
  EXPECT_EQ(ResultWithoutPath(from_file), ResultWithoutPath(from_decoded));
}

TEST(DecodedRecording, AMaskedReplayOfEveryUnitEqualsTheReplayOfTheFile) {
  const WhiskerMask all = ParseWhiskerConfiguration("S1");  // every unit
  ASSERT_EQ(all.count(), 64u);
  ReplayOptions options;
  const DecodedRecording decoded = DecodeRecording(LineDataset(), Sha256OfFile(LineDataset()), all, options);
  for (const char* configuration : {"S2", "N3"}) {
    options.configuration = configuration;
    options.estimator = "core";
    const std::string dir = ::testing::TempDir() + "/decoded_" + configuration;
    RunReplay(LineDataset(), options, dir + "_file");
    RunReplay(decoded, options, dir + "_decoded");
    ExpectSameRuns(dir + "_file", dir + "_decoded");
  }
}

TEST(DecodedRecording, InjectedFaultsAndTheirReportAreThoseOfTheMaskedUnitsOnly) {
  ReplayOptions options;
  options.faults = ParseSensorFaultPlan("frozen:12@5,zero:40@8,dropped:0.02", 3);
  options.configuration = "S2";
  options.estimator = "core";
  const DecodedRecording decoded =
      DecodeRecording(LineDataset(), Sha256OfFile(LineDataset()), ParseWhiskerConfiguration("S1"), options);
  const std::string dir = ::testing::TempDir() + "/decoded_faults";
  const ReplayResult file = RunReplay(LineDataset(), options, dir + "_file");
  RunReplay(decoded, options, dir + "_decoded");
  ExpectSameRuns(dir + "_file", dir + "_decoded");
  EXPECT_GT(file.run.sensor_faults.dropped_frames, 0);
}

TEST(DecodedRecording, IsRefusedForAUnitItDidNotDecode) {
  ReplayOptions options;
  const DecodedRecording decoded =
      DecodeRecording(LineDataset(), Sha256OfFile(LineDataset()), ParseWhiskerConfiguration("S2"), options);
  options.configuration = "N8";
  EXPECT_EQ(WhyNotReplayable(decoded, options, ParseWhiskerConfiguration("N8")),
            "configuration N8 enables whiskers that were not decoded");
  EXPECT_THROW(RunReplay(decoded, options, ::testing::TempDir() + "/never"), std::invalid_argument);
}

TEST(DecodedRecording, IsRefusedForOtherFrontEndOptions) {
  ReplayOptions options;
  const DecodedRecording decoded =
      DecodeRecording(LineDataset(), Sha256OfFile(LineDataset()), ParseWhiskerConfiguration("S2"), options);
  options.zeroing_frames = 20;
  EXPECT_EQ(WhyNotReplayable(decoded, options, ParseWhiskerConfiguration("S2")),
            "the recording was decoded with other front-end options (zeroing, inverse, faults or detection)");
}

}  // namespace
}  // namespace wb
