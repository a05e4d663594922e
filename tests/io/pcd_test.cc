#include <gtest/gtest.h>

#include "io/pcd.h"

namespace wb {
namespace {

TEST(Pcd, DecodeReturnsEveryPointEncodeWrote) {
  const std::vector<Eigen::Vector3d> points = {{1.5, -2.25, 0.125}, {0, 0, 0}, {-7.0, 3.0, 0.5}};
  const std::vector<Eigen::Vector3d> decoded = DecodePcd(EncodePcd(points), "map.pcd");
  ASSERT_EQ(decoded.size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) EXPECT_EQ(decoded[i], points[i]) << i;
  EXPECT_TRUE(DecodePcd(EncodePcd({}), "empty.pcd").empty());
}

void ExpectRejected(const std::string& bytes, const std::string& message) {
  try {
    DecodePcd(bytes, "bad.pcd");
    FAIL() << "accepted: " << message;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'bad.pcd' at byte"), std::string::npos) << e.what();
  }
}

// `bytes` with its first `from` made `to`.
std::string Replaced(std::string bytes, const std::string& from, const std::string& to) {
  return bytes.replace(bytes.find(from), from.size(), to);
}

TEST(Pcd, DecodeRejectsWhatTheBenchNeverWritesNamingTheOffset) {
  const std::string good = EncodePcd({{1, 2, 3}, {4, 5, 6}});
  ExpectRejected(good.substr(0, good.size() - 1), "expected 24 bytes of points, found 23");
  ExpectRejected(good.substr(0, 60), "header ends before 'DATA binary'");
  ExpectRejected(Replaced(good, "DATA binary", "DATA ascii "), "expected 'DATA binary'");
  ExpectRejected(Replaced(good, "FIELDS x y z", "FIELDS x y r"), "expected 'FIELDS x y z'");
  ExpectRejected(Replaced(good, "POINTS 2", "POINTS 99999999999"), "expected 'POINTS <count>'");
  ExpectRejected(Replaced(good, "WIDTH 2", "WIDTH 3"), "WIDTH 3 and POINTS 2 differ");
}

}  // namespace
}  // namespace wb
