// The contact export holds exactly what the replay's estimators see: read
// back, each frame's PointCloud2 is the sensor front end's contacts of the
// same configuration; /odom is the dataset's; the same input gives the same
// bytes; a refusal leaves no file.

#include "replay/contact_export.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "common/file_util.h"
#include "io/dataset_reader.h"
#include "io/mcap_reader.h"
#include "io/ros_messages.h"
#include "replay/sensor_front_end.h"
#include "tests/common/broken_rule.h"
#include "tests/common/per_test_directory.h"
#include "tests/replay/line_recording.h"

namespace wb {
namespace {

namespace fs = std::filesystem;

// The first 12 s of the line track: 2 s standing still, then the first box.
const std::string& LineDataset() {
  static const std::string path = RecordLineTrack("contact_export_line_12s.mcap", 12.0);
  return path;
}

TEST(ContactExportOptions, DefaultsAreValidAndThoseOfTheReplayAndTheDatasetWriter) {
  std::string why;
  EXPECT_TRUE(ContactExportOptions{}.IsValid(&why)) << why;
  EXPECT_EQ(ContactExportOptions{}.configuration, ReplayOptions{}.configuration);
  EXPECT_EQ(ContactExportOptions{}.compression, McapWriterOptions{}.compression);
}

INSTANTIATE_TEST_SUITE_P(
    ContactExportOptions, RuleTest,
    testing::Values(Broken<ContactExportOptions>(
        "CompressionMustBeOneMcapKnows", [](ContactExportOptions* o) { o->compression = "xz"; },
        "compression must be \"zstd\", \"lz4\" or \"\" (none), got \"xz\"")),
    RuleName);

// The front end's contacts per frame, as a replay's estimator gets them.
std::vector<EstimatorFrame> FrontEndFrames(const std::string& configuration) {
  const DatasetReader reader(LineDataset());
  ReplayOptions options;
  SensorFrontEnd front_end(reader.header(), ParseWhiskerConfiguration(configuration), options);
  std::vector<EstimatorFrame> frames;
  reader.ForEachFrame([&](const SimFrame& recorded) {
    front_end.Add(recorded, [&](const SimFrame&, const EstimatorFrame& input) { frames.push_back(input); });
  });
  return frames;
}

// A point of a cloud, decoded by the cloud's own field table.
struct Point {
  float x = 0, y = 0, z = 0;
  uint16_t whisker = 0;
};

std::vector<Point> PointsOf(const ros::PointCloud2& cloud) {
  std::map<std::string, uint32_t> offset;
  for (const ros::PointField& f : cloud.fields) offset[f.name] = f.offset;
  std::vector<Point> points(cloud.width);
  for (uint32_t i = 0; i < cloud.width; ++i) {
    const uint8_t* p = cloud.data.data() + static_cast<size_t>(i) * cloud.point_step;
    std::memcpy(&points[i].x, p + offset.at("x"), 4);  // little-endian, as the machine
    std::memcpy(&points[i].y, p + offset.at("y"), 4);
    std::memcpy(&points[i].z, p + offset.at("z"), 4);
    std::memcpy(&points[i].whisker, p + offset.at("whisker"), 2);
  }
  return points;
}

// The same message but for the orientation, which the dataset reader hands on as a rotation matrix
// (io/dataset_reader.h): a quaternion from it is the recorded one to within rounding.
void ExpectSameOdometry(const std::vector<uint8_t>& exported_cdr, const std::vector<uint8_t>& recorded_cdr) {
  ros::Odometry exported = ros::DeserializeMessage<ros::Odometry>(exported_cdr);
  const ros::Odometry recorded = ros::DeserializeMessage<ros::Odometry>(recorded_cdr);
  ros::Quaternion& q = exported.pose.pose.orientation;
  const ros::Quaternion& r = recorded.pose.pose.orientation;
  EXPECT_NEAR(q.x, r.x, 1e-15);
  EXPECT_NEAR(q.y, r.y, 1e-15);
  EXPECT_NEAR(q.z, r.z, 1e-15);
  EXPECT_NEAR(q.w, r.w, 1e-15);
  q = r;
  EXPECT_EQ(ros::SerializeMessage(exported), recorded_cdr) << "at " << recorded.header.stamp.sec << " s "
                                                         << recorded.header.stamp.nanosec << " ns";
}

class ContactExportTest : public PerTestDirectoryTest {
 protected:
  std::string Export(const std::string& name, const ContactExportOptions& options,
                     ContactExportSummary* summary = nullptr) {
    const std::string path = (dir_ / name).string();
    const ContactExportSummary s = ExportContacts(LineDataset(), options, path);
    if (summary != nullptr) *summary = s;
    return path;
  }
  size_t FilesInDir() const {
    return static_cast<size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
};

TEST_F(ContactExportTest, EveryFramesCloudHoldsTheFrontEndsContactsOfTheConfiguration) {
  ContactExportOptions options;
  options.configuration = "S2";
  ContactExportSummary summary;
  const McapReader exported(Export("contacts.mcap", options, &summary));
  const std::vector<EstimatorFrame> expected = FrontEndFrames("S2");
  const std::vector<McapMessage> clouds = exported.ReadMessages("/whiskers/contacts");
  ASSERT_EQ(clouds.size(), expected.size());
  EXPECT_EQ(summary.frames, expected.size());
  uint64_t contacts = 0, frames_with_contacts = 0;
  for (size_t k = 0; k < clouds.size(); ++k) {
    const auto cloud = ros::DeserializeMessage<ros::PointCloud2>(clouds[k].data);
    EXPECT_EQ(clouds[k].log_time_ns, static_cast<uint64_t>(expected[k].stamp_ns));
    EXPECT_EQ(cloud.header.frame_id, "base_link");
    const std::vector<Point> points = PointsOf(cloud);
    ASSERT_EQ(points.size(), expected[k].contacts.size()) << "frame " << k;
    for (size_t i = 0; i < points.size(); ++i) {
      const TipObservation& tip = expected[k].contacts[i];
      EXPECT_EQ(points[i].whisker, tip.whisker);
      EXPECT_EQ(points[i].x, static_cast<float>(tip.tip_robot_m.x()));
      EXPECT_EQ(points[i].y, static_cast<float>(tip.tip_robot_m.y()));
      EXPECT_EQ(points[i].z, static_cast<float>(tip.tip_robot_m.z()));
    }
    contacts += points.size();
    frames_with_contacts += !points.empty();
  }
  EXPECT_GT(contacts, 0u) << "the line's first box was not touched: the test would prove nothing";
  EXPECT_LT(frames_with_contacts, clouds.size()) << "standing still, nothing touches";
  EXPECT_EQ(summary.contacts, contacts);
  EXPECT_EQ(summary.frames_with_contacts, frames_with_contacts);
  EXPECT_EQ(summary.enabled_whiskers, static_cast<int>(ParseWhiskerConfiguration("S2").count()));
  EXPECT_EQ(summary.dataset_sha256, Sha256OfFile(LineDataset()));
}

TEST_F(ContactExportTest, OdometryIsTheDatasetsAndTfStaticHasTheEnabledWhiskersOnly) {
  ContactExportOptions options;
  options.configuration = "custom:2,9,60";
  const McapReader exported(Export("contacts.mcap", options));
  const McapReader recorded(LineDataset());
  const std::vector<McapMessage> odom = exported.ReadMessages("/odom");
  const std::vector<McapMessage> recorded_odom = recorded.ReadMessages("/odom");
  ASSERT_EQ(odom.size(), recorded_odom.size());
  for (size_t k = 0; k < odom.size(); ++k) ExpectSameOdometry(odom[k].data, recorded_odom[k].data);
  EXPECT_EQ(exported.ReadMessages("/tf").size(), odom.size());
  const std::vector<McapMessage> statics = exported.ReadMessages("/tf_static");
  ASSERT_EQ(statics.size(), 1u);
  const auto tf_static = ros::DeserializeMessage<ros::TFMessage>(statics[0].data);
  ASSERT_EQ(tf_static.transforms.size(), 3u);
  EXPECT_EQ(tf_static.transforms[0].child_frame_id, "whisker_02");
  EXPECT_EQ(tf_static.transforms[1].child_frame_id, "whisker_09");
  EXPECT_EQ(tf_static.transforms[2].child_frame_id, "whisker_60");
  EXPECT_EQ(exported.metadata().at(0).entries.at("whiskers"), "2,9,60");
}

TEST_F(ContactExportTest, TheSameDatasetAndOptionsGiveTheSameBytesAndTheCompressionOnlyTheBytes) {
  ContactExportOptions options;
  const std::string first = Export("first.mcap", options);
  const std::string second = Export("second.mcap", options);
  EXPECT_EQ(ReadFileToString(first), ReadFileToString(second));
  options.compression = "";
  const std::string uncompressed = Export("uncompressed.mcap", options);
  EXPECT_NE(ReadFileToString(first), ReadFileToString(uncompressed));
  const std::vector<McapMessage> a = McapReader(first).ReadMessages("/whiskers/contacts");
  const std::vector<McapMessage> b = McapReader(uncompressed).ReadMessages("/whiskers/contacts");
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].data, b[k].data) << k;
  EXPECT_EQ(FilesInDir(), 3u) << "no temporary file left";
}

TEST_F(ContactExportTest, ARefusalLeavesNoFile) {
  ContactExportOptions options;
  options.configuration = "N9";
  EXPECT_THROW(Export("never.mcap", options), std::invalid_argument);
  options = ContactExportOptions{};
  options.compression = "xz";
  EXPECT_EQ(InvalidArgumentOf([&] { Export("never.mcap", options); }),
            "export: compression must be \"zstd\", \"lz4\" or \"\" (none), got \"xz\"");
  const std::string not_a_dataset = (dir_ / "not_a_dataset.mcap").string();
  WriteFileAtomically(not_a_dataset, "not an MCAP file");
  EXPECT_THROW(ExportContacts(not_a_dataset, ContactExportOptions{}, (dir_ / "never.mcap").string()),
               std::runtime_error);
  EXPECT_THROW(ExportContacts(LineDataset(), ContactExportOptions{}, (dir_ / "no_folder" / "never.mcap").string()),
               std::runtime_error);
  EXPECT_EQ(FilesInDir(), 1u) << "only the file that is not a dataset";
}

TEST_F(ContactExportTest, RefusesADatasetShorterThanTheZeroingFrames) {
  const std::string short_dataset = RecordLineTrack("contact_export_line_50ms.mcap", 0.05);
  const std::string output = (dir_ / "never.mcap").string();
  try {
    ExportContacts(short_dataset, ContactExportOptions{}, output);
    FAIL() << "exported a dataset the front end cannot zero on";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(" frames; the sensor front end needs at least 10 to zero the whiskers on"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(FilesInDir(), 0u);
}

TEST_F(ContactExportTest, RefusesToOverwriteTheDataset) {
  const std::string copy = (dir_ / "dataset.mcap").string();
  fs::copy_file(LineDataset(), copy);
  try {
    ExportContacts(copy, ContactExportOptions{}, copy);
    FAIL() << "exported over its own dataset";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "export: the output '" + copy + "' is the dataset itself; expected another path");
  }
  EXPECT_EQ(ReadFileToString(copy), ReadFileToString(LineDataset()));
}

}  // namespace
}  // namespace wb
