#include "io/pcd.h"

#include <cstring>
#include <sstream>
#include <stdexcept>

namespace wb {

std::string EncodePcd(const std::vector<Eigen::Vector3d>& points_m) {
  std::ostringstream out;
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      << "WIDTH " << points_m.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points_m.size()
      << "\nDATA binary\n";
  std::string data = out.str();
  for (const Eigen::Vector3d& p : points_m) {
    for (int i = 0; i < 3; ++i) {
      const float value = static_cast<float>(p[i]);
      char bytes[4];
      std::memcpy(bytes, &value, 4);  // little-endian on every platform we build for
      data.append(bytes, 4);
    }
  }
  return data;
}

std::vector<Eigen::Vector3d> DecodePcd(const std::string& bytes, const std::string& source) {
  // Header lines as EncodePcd writes them; WIDTH and POINTS carry the count.
  const std::vector<std::string> expected = {"VERSION 0.7", "FIELDS x y z", "SIZE 4 4 4", "TYPE F F F",
                                             "COUNT 1 1 1", "WIDTH", "HEIGHT 1", "VIEWPOINT 0 0 0 1 0 0 0",
                                             "POINTS", "DATA binary"};
  size_t offset = 0;
  auto fail = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error("'" + source + "' at byte " + std::to_string(offset) + ": " + what);
  };
  auto next_line = [&]() {
    const size_t end = bytes.find('\n', offset);
    if (end == std::string::npos) throw fail("header ends before 'DATA binary'");
    std::string line = bytes.substr(offset, end - offset);
    offset = end + 1;
    return line;
  };
  std::string line = next_line();
  while (!line.empty() && line[0] == '#') line = next_line();
  uint64_t width = 0, points = 0;
  for (size_t i = 0; i < expected.size(); ++i) {
    if (i > 0) line = next_line();
    const std::string& want = expected[i];
    if (want == "WIDTH" || want == "POINTS") {
      uint64_t* count = want == "WIDTH" ? &width : &points;
      const std::string prefix = want + " ";
      const bool digits_only = line.size() > prefix.size() && line.size() <= prefix.size() + 10 &&
                               line.find_first_not_of("0123456789", prefix.size()) == std::string::npos;
      if (line.compare(0, prefix.size(), prefix) != 0 || !digits_only) {
        throw fail("expected '" + want + " <count>', got '" + line.substr(0, 40) + "'");
      }
      *count = std::stoull(line.substr(prefix.size()));
    } else if (line != want) {
      throw fail("expected '" + want + "' (an x y z float32 binary PCD as whiskerbench writes), got '" +
                 line.substr(0, 40) + "'");
    }
  }
  if (width != points) {
    throw fail("WIDTH " + std::to_string(width) + " and POINTS " + std::to_string(points) + " differ");
  }
  if (bytes.size() - offset != 12 * points) {
    throw fail("expected " + std::to_string(12 * points) + " bytes of points, found " +
               std::to_string(bytes.size() - offset));
  }
  std::vector<Eigen::Vector3d> points_m(points);
  for (uint64_t i = 0; i < points; ++i) {
    float xyz[3];
    std::memcpy(xyz, bytes.data() + offset + 12 * i, 12);
    points_m[i] = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  }
  return points_m;
}

}  // namespace wb
