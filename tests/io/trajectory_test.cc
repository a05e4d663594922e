// TUM trajectory text: exact round trip, the written format ([tum-rgbd];
// [evo: evo/tools/file_interface.py]) and ReadTum's rejections with file and line in the message.

#include "io/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tests/common/per_test_directory.h"

namespace wb {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

StampedPose MakePose(double stamp_s, const Eigen::Vector3d& position_m, double angle_rad,
                     const Eigen::Vector3d& axis) {
  StampedPose pose;
  pose.stamp_s = stamp_s;
  pose.T_world_robot.linear() = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
  pose.T_world_robot.translation() = position_m;
  return pose;
}

class TrajectoryTest : public PerTestDirectoryTest {
 protected:

  // Writes 'text' verbatim to a file in the test directory.
  fs::path WriteText(const std::string& text) const {
    const fs::path path = dir_ / "input.tum";
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // The runtime_error message ReadTum gives for 'text'; empty if it accepts it.
  std::string ReadTumError(const std::string& text) const {
    try {
      ReadTum(WriteText(text).string());
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  std::string Where(int line) const {
    return (dir_ / "input.tum").string() + ":" + std::to_string(line) + ": ";
  }

};

constexpr const char* kGoodLine = "1.000000000 0.5 -1.25 0.1 0 0 0 1\n";

TEST_F(TrajectoryTest, RoundTripKeepsPositionsExactlyAndStampsToTheNanosecond) {
  Trajectory written;
  for (int k = 0; k < 50; ++k) {
    written.push_back(MakePose(12.3456789012 + 0.01 * k,
                               {std::sin(0.1 * k) * 3.7, std::cos(0.1 * k) * 2.1, 0.1 / 3.0},
                               0.13 * k, {0.2, -0.3, 1.0}));
  }
  const fs::path path = dir_ / "round_trip.tum";
  WriteTum(path.string(), written);
  const Trajectory read = ReadTum(path.string());

  ASSERT_EQ(read.size(), written.size());
  for (size_t i = 0; i < read.size(); ++i) {
    EXPECT_NEAR(read[i].stamp_s, written[i].stamp_s, 0.5e-9) << "pose " << i;
    EXPECT_EQ(read[i].T_world_robot.translation(), written[i].T_world_robot.translation())
        << "pose " << i;
    EXPECT_LT((read[i].T_world_robot.linear() - written[i].T_world_robot.linear()).norm(), 1e-15)
        << "pose " << i;
  }
}

TEST_F(TrajectoryTest, WrittenLinesHaveEightSingleSpacedFieldsAndNineStampDecimals) {
  const fs::path path = dir_ / "format.tum";
  WriteTum(path.string(), {MakePose(1.5, {0.25, -2.0, 0.0}, 0.0, {0, 0, 1})},
           "ground truth\nframe: world");
  EXPECT_EQ(ReadText(path), "# ground truth\n# frame: world\n1.500000000 0.25 -2 0 0 0 0 1\n");
}

TEST_F(TrajectoryTest, WrittenQuaternionsHaveNonNegativeW) {
  Trajectory written;
  // Rotations near pi (negative trace), where Eigen's matrix-to-quaternion
  // conversion makes the largest vector component positive and w may be < 0.
  for (int k = 0; k < 20; ++k) {
    written.push_back(MakePose(k, {0, 0, 0}, M_PI - 0.3 + 0.03 * k, {-1.0, 0.1 * k - 1.0, 0.2}));
  }
  const fs::path path = dir_ / "w.tum";
  WriteTum(path.string(), written);
  std::istringstream lines(ReadText(path));
  int checked = 0;
  for (std::string line; std::getline(lines, line); ++checked) {
    const double qw = std::stod(line.substr(line.rfind(' ') + 1));
    EXPECT_GE(qw, 0.0) << line;
  }
  EXPECT_EQ(checked, 20);
}

TEST_F(TrajectoryTest, WriteReplacesTheFileAndLeavesNoTemporaryFile) {
  const fs::path path = dir_ / "replace.tum";
  std::ofstream(path) << "old content\n";
  WriteTum(path.string(), {MakePose(0.0, {1, 2, 3}, 0.0, {0, 0, 1})});
  EXPECT_EQ(ReadText(path), "0.000000000 1 2 3 0 0 0 1\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(TrajectoryTest, WriteIntoAMissingDirectoryFailsNamingThePath) {
  const std::string path = (dir_ / "missing" / "out.tum").string();
  try {
    WriteTum(path, {MakePose(0.0, {0, 0, 0}, 0.0, {0, 0, 1})});
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST_F(TrajectoryTest, WriteRejectsStampsThatDoNotIncreaseByOneNanosecond) {
  const std::string path = (dir_ / "out.tum").string();
  const StampedPose a = MakePose(1.0, {0, 0, 0}, 0.0, {0, 0, 1});
  EXPECT_THROW(WriteTum(path, {a, MakePose(0.5, {0, 0, 0}, 0.0, {0, 0, 1})}),
               std::invalid_argument);
  EXPECT_THROW(WriteTum(path, {a, a}), std::invalid_argument);
  EXPECT_THROW(WriteTum(path, {a, MakePose(1.0 + 1e-10, {0, 0, 0}, 0.0, {0, 0, 1})}),
               std::invalid_argument);
  EXPECT_NO_THROW(WriteTum(path, {a, MakePose(1.0 + 1e-9, {0, 0, 0}, 0.0, {0, 0, 1})}));
}

TEST_F(TrajectoryTest, WriteRejectsNonFinitePosesAndNonRotations) {
  const std::string path = (dir_ / "out.tum").string();
  StampedPose nan_pose = MakePose(0.0, {0, 0, 0}, 0.0, {0, 0, 1});
  nan_pose.T_world_robot.translation().y() = NAN;
  EXPECT_THROW(WriteTum(path, {nan_pose}), std::invalid_argument);
  StampedPose scaled = MakePose(0.0, {0, 0, 0}, 0.0, {0, 0, 1});
  scaled.T_world_robot.linear() *= 1.01;
  EXPECT_THROW(WriteTum(path, {scaled}), std::invalid_argument);
  StampedPose reflected = MakePose(0.0, {0, 0, 0}, 0.0, {0, 0, 1});
  reflected.T_world_robot.linear()(2, 2) = -1.0;
  EXPECT_THROW(WriteTum(path, {reflected}), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
  // A pose that cannot be written after good ones leaves no partial file either.
  EXPECT_THROW(WriteTum(path, {MakePose(0.0, {0, 0, 0}, 0.0, {0, 0, 1}), nan_pose}), std::invalid_argument);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 0);
}

TEST_F(TrajectoryTest, ReadSkipsCommentsButCountsThemInLineNumbers) {
  const Trajectory read =
      ReadTum(WriteText("# header\n" + std::string(kGoodLine) + "#\n").string());
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].stamp_s, 1.0);
  EXPECT_EQ(read[0].T_world_robot.translation(), Eigen::Vector3d(0.5, -1.25, 0.1));
  EXPECT_EQ(ReadTumError("# header\n1 2 3\n"),
            Where(2) +
                "3 space-separated fields; expected exactly 8 ('timestamp tx ty tz qx qy qz qw'), "
                "single spaces, no trailing space");
}

TEST_F(TrajectoryTest, ReadAcceptsEvoOutputAndAFileWithoutFinalNewline) {
  // evo writes with numpy.savetxt(delimiter=" "), format %.18e.
  const Trajectory read = ReadTum(
      WriteText("1.403636580013555527e+09 4.688318999999999795e+00 -1.786937999999999889e+00 "
                "7.833499999999999375e-01 0.000000000000000000e+00 0.000000000000000000e+00 "
                "0.000000000000000000e+00 1.000000000000000000e+00")
          .string());
  ASSERT_EQ(read.size(), 1u);
  EXPECT_DOUBLE_EQ(read[0].stamp_s, 1403636580.013555527);
  EXPECT_DOUBLE_EQ(read[0].T_world_robot.translation().x(), 4.688319);
}

TEST_F(TrajectoryTest, ReadRejectsSevenColumnsWithTheLineNumber) {
  const std::string error = ReadTumError(std::string(kGoodLine) + "2.0 0 0 0 0 0 1\n");
  EXPECT_EQ(error.rfind(Where(2) + "7 space-separated fields", 0), 0u) << error;
}

TEST_F(TrajectoryTest, ReadRejectsATrailingSpace) {
  const std::string error = ReadTumError(std::string(kGoodLine) + "2.0 0 0 0 0 0 0 1 \n");
  EXPECT_EQ(error.rfind(Where(2) + "9 space-separated fields with an empty one", 0), 0u) << error;
}

TEST_F(TrajectoryTest, ReadRejectsDoubleSpacesAndTabs) {
  EXPECT_EQ(ReadTumError("1.0  0 0 0 0 0 0 1\n").rfind(Where(1) + "9 space-separated fields", 0),
            0u);
  EXPECT_EQ(ReadTumError("1.0\t0 0 0 0 0 0 1\n").rfind(Where(1) + "7 space-separated fields", 0),
            0u);
}

TEST_F(TrajectoryTest, ReadRejectsNaNAndInfinity) {
  EXPECT_EQ(ReadTumError(std::string(kGoodLine) + "2.0 nan 0 0 0 0 0 1\n"),
            Where(2) + "tx is 'nan'; expected a finite number");
  EXPECT_EQ(ReadTumError("inf 0 0 0 0 0 0 1\n"),
            Where(1) + "timestamp is 'inf'; expected a finite number");
}

TEST_F(TrajectoryTest, ReadRejectsTextThatIsNotANumber) {
  EXPECT_EQ(
      ReadTumError("1.0 0 0 0.5m 0 0 0 1\n"),
      Where(1) + "tz '0.5m' is not a number; expected a decimal number such as 1.25 or -3e-2");
  EXPECT_EQ(
      ReadTumError("1.0 0 0 1e999 0 0 0 1\n").rfind(Where(1) + "tz '1e999' is not a number", 0),
      0u);
}

TEST_F(TrajectoryTest, ReadRejectsADecreasingOrRepeatedStamp) {
  EXPECT_EQ(ReadTumError(std::string(kGoodLine) + "# c\n0.5 0 0 0 0 0 0 1\n"),
            Where(3) +
                "timestamp 0.5 s is not after the previous one (1 s); expected strictly "
                "increasing timestamps");
  EXPECT_EQ(ReadTumError(std::string(kGoodLine) + kGoodLine).rfind(Where(2) + "timestamp 1 s", 0),
            0u);
}

TEST_F(TrajectoryTest, ReadRejectsCrlfEmptyLinesAndOverlongLines) {
  EXPECT_EQ(ReadTumError("1.0 0 0 0 0 0 0 1\r\n"),
            Where(1) + "carriage return (CRLF line ending); expected '\\n' line endings");
  EXPECT_EQ(ReadTumError(std::string(kGoodLine) + "\n").rfind(Where(2) + "empty line", 0), 0u);
  const std::string error = ReadTumError("#" + std::string(kMaxTumLineBytes, 'x') + "\n");
  EXPECT_EQ(error, Where(1) + "line of 4097 bytes; expected at most 4096") << error;
}

TEST_F(TrajectoryTest, ReadRejectsANonUnitQuaternion) {
  const std::string error = ReadTumError("1.0 0 0 0 0 0 0 2\n");
  EXPECT_EQ(error.rfind(Where(1) + "quaternion norm 2; expected a unit quaternion", 0), 0u)
      << error;
  // Rounded to 9 digits is still a unit quaternion.
  EXPECT_EQ(ReadTumError("1.0 0 0 0 0.707106781 0 0 0.707106781\n"), "");
}

TEST_F(TrajectoryTest, ReadRejectsEmptyAndMissingFiles) {
  EXPECT_NE(ReadTumError("# only a comment\n").find("contains no poses"), std::string::npos);
  EXPECT_THROW(ReadTum((dir_ / "does_not_exist.tum").string()), std::runtime_error);
}

}  // namespace
}  // namespace wb
