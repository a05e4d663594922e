#include "io/trajectory.h"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "common/file_util.h"

namespace wb {
namespace {

// TUM column names, for error messages.
constexpr std::array<const char*, 8> kTumFieldNames = {"timestamp", "tx", "ty", "tz",
                                                       "qx",        "qy", "qz", "qw"};

// Deviation from orthonormality (max |R^T R - I| entry, |det R - 1|) that
// WriteTum accepts as rounding; anything larger is not a rotation.
constexpr double kRotationTolerance = 1e-6;

std::string PoseWhere(size_t index, double stamp_s) {
  std::ostringstream where;
  where.precision(17);
  where << "pose " << index << " (stamp " << stamp_s << " s)";
  return where.str();
}

// Shortest decimal text that parses back to exactly 'value' (std::to_chars
// without a precision: locale-independent, deterministic).
void AppendShortest(std::string& line, double value) {
  std::array<char, 32> text;
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  line.append(text.data(), result.ptr);
}

// Stamp with 9 decimals in fixed notation (1 ns, our choice).
std::string StampText(double stamp_s) {
  std::array<char, 64> text;
  const auto result =
      std::to_chars(text.data(), text.data() + text.size(), stamp_s, std::chars_format::fixed, 9);
  if (result.ec != std::errc()) {
    throw std::invalid_argument("WriteTum: stamp " + std::to_string(stamp_s) +
                                " s does not fit in 64 characters; expected seconds below 1e50");
  }
  return std::string(text.data(), result.ptr);
}

// Parses one complete field (no leading '+', no surrounding spaces, like
// std::from_chars); false if any character is left over or out of range.
bool ParseDouble(std::string_view field, double& value) {
  const char* end = field.data() + field.size();
  const auto result = std::from_chars(field.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

[[noreturn]] void ThrowAt(const std::string& path, size_t line_number, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " + what);
}

std::string Shorten(std::string_view text) {
  constexpr size_t kMaxShown = 40;
  return text.size() <= kMaxShown ? std::string(text)
                                  : std::string(text.substr(0, kMaxShown)) + "...";
}

// The 8 fields of a pose line. Split on single spaces: a leading, trailing or
// doubled space shows up as an empty field, exactly as in evo's
// csv.reader(delimiter=" ").
std::array<std::string_view, 8> SplitTumFields(const std::string& path, size_t line_number,
                                               std::string_view line) {
  std::array<std::string_view, 8> fields;
  size_t field_count = 0;
  bool empty_field = false;
  size_t begin = 0;
  while (true) {
    const size_t end = line.find(' ', begin);
    const std::string_view field =
        line.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
    if (field.empty()) empty_field = true;
    if (field_count < fields.size()) fields[field_count] = field;
    ++field_count;
    if (end == std::string_view::npos) break;
    begin = end + 1;
  }
  if (field_count != 8 || empty_field) {
    ThrowAt(path, line_number,
            std::to_string(field_count) + " space-separated fields" +
                (empty_field ? " with an empty one (leading, trailing or double space)" : "") +
                "; expected exactly 8 ('timestamp tx ty tz qx qy qz qw'), single spaces, no "
                "trailing space");
  }
  return fields;
}

std::array<double, 8> ParseTumValues(const std::string& path, size_t line_number,
                                     const std::array<std::string_view, 8>& fields) {
  std::array<double, 8> values;
  for (size_t k = 0; k < 8; ++k) {
    if (!ParseDouble(fields[k], values[k])) {
      ThrowAt(path, line_number,
              std::string(kTumFieldNames[k]) + " '" + Shorten(fields[k]) +
                  "' is not a number; expected a decimal number such as 1.25 or -3e-2");
    }
    if (!std::isfinite(values[k])) {
      ThrowAt(path, line_number,
              std::string(kTumFieldNames[k]) + " is '" + std::string(fields[k]) +
                  "'; expected a finite number");
    }
  }
  return values;
}

// The pose of one line's values, after the poses read before it.
StampedPose TumPose(const std::string& path, size_t line_number,
                    const std::array<double, 8>& values, const Trajectory& before) {
  const double stamp_s = values[0];
  if (!before.empty() && !(stamp_s > before.back().stamp_s)) {
    std::ostringstream what;
    what.precision(17);
    what << "timestamp " << stamp_s << " s is not after the previous one ("
         << before.back().stamp_s << " s); expected strictly increasing timestamps";
    ThrowAt(path, line_number, what.str());
  }
  Eigen::Quaterniond q(values[7], values[4], values[5], values[6]);  // (w, x, y, z)
  if (std::abs(q.norm() - 1.0) > kTumQuaternionNormTolerance) {
    std::ostringstream what;
    what << "quaternion norm " << q.norm() << "; expected a unit quaternion (within "
         << kTumQuaternionNormTolerance << ") in the order qx qy qz qw";
    ThrowAt(path, line_number, what.str());
  }
  q.normalize();

  StampedPose pose;
  pose.stamp_s = stamp_s;
  pose.T_world_robot.linear() = q.toRotationMatrix();
  pose.T_world_robot.translation() = Eigen::Vector3d(values[1], values[2], values[3]);
  return pose;
}

}  // namespace

void WriteTum(const std::string& path, const Trajectory& trajectory, const std::string& comment) {
  WriteTum(
      path,
      [&trajectory](const std::function<void(const StampedPose&)>& visit) {
        for (const StampedPose& pose : trajectory) visit(pose);
      },
      comment);
}

void WriteTum(const std::string& path, const PoseStream& poses, const std::string& comment) {
  // Line by line into the temporary file (a 1 km run's trajectory is 60 MB of
  // text); a pose that cannot be written removes it again.
  WriteFileAtomically(path, [&](std::ostream& out) {
    if (!comment.empty()) {
      std::istringstream comment_lines(comment);
      for (std::string line; std::getline(comment_lines, line);) out << "# " << line << '\n';
    }

    // The previous stamp as ReadTum will see it (after rounding to 9 decimals),
    // so two stamps closer than 1 ns cannot produce an unreadable file.
    double previous_written_stamp_s = -INFINITY;
    std::string line;
    size_t i = 0;
    poses([&](const StampedPose& pose) {
      const Eigen::Vector3d& p = pose.T_world_robot.translation();
      const Eigen::Matrix3d R = pose.T_world_robot.linear();
      if (!std::isfinite(pose.stamp_s) || !p.allFinite() || !R.allFinite()) {
        throw std::invalid_argument("WriteTum: " + PoseWhere(i, pose.stamp_s) +
                                    " has a non-finite stamp or pose; expected finite numbers");
      }
      const double orthonormality_error =
          (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
      if (orthonormality_error > kRotationTolerance ||
          std::abs(R.determinant() - 1.0) > kRotationTolerance) {
        throw std::invalid_argument("WriteTum: " + PoseWhere(i, pose.stamp_s) +
                                    " has a rotation part that is not a rotation matrix; expected "
                                    "R^T R = I and det R = 1 within 1e-6");
      }
      const std::string stamp_text = StampText(pose.stamp_s);
      double written_stamp_s = 0.0;
      ParseDouble(stamp_text, written_stamp_s);  // our own digits: always parses
      if (!(written_stamp_s > previous_written_stamp_s)) {
        throw std::invalid_argument("WriteTum: " + PoseWhere(i, pose.stamp_s) +
                                    " is not later than the previous pose by at least 1 ns once "
                                    "written with 9 decimals; expected strictly increasing stamps");
      }
      previous_written_stamp_s = written_stamp_s;

      Eigen::Quaterniond q(R);
      q.normalize();
      if (q.w() < 0) q.coeffs() = -q.coeffs();
      line = stamp_text;
      for (double value : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) {
        if (value == 0.0) value = 0.0;  // "-0" (e.g. from the sign flip) prints as "0"
        line += ' ';
        AppendShortest(line, value);
      }
      line += '\n';
      out.write(line.data(), static_cast<std::streamsize>(line.size()));
      ++i;
    });
  });
}

Trajectory ReadTum(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("ReadTum: cannot open '" + path + "': " + std::strerror(errno));

  Trajectory trajectory;
  std::string line;
  size_t line_number = 0;
  // getline() with a length check afterwards: a multi-megabyte line costs
  // memory once, but the file is rejected at its first over-long line.
  while (std::getline(in, line)) {
    ++line_number;
    if (line.size() > kMaxTumLineBytes) {
      ThrowAt(path, line_number,
              "line of " + std::to_string(line.size()) + " bytes; expected at most " +
                  std::to_string(kMaxTumLineBytes));
    }
    if (line.find('\r') != std::string::npos) {
      ThrowAt(path, line_number, "carriage return (CRLF line ending); expected '\\n' line endings");
    }
    if (!line.empty() && line[0] == '#') continue;
    if (line.empty()) {
      ThrowAt(path, line_number,
              "empty line; expected 'timestamp tx ty tz qx qy qz qw' or a '#' comment");
    }
    const std::array<double, 8> values =
        ParseTumValues(path, line_number, SplitTumFields(path, line_number, line));
    trajectory.push_back(TumPose(path, line_number, values, trajectory));
  }
  if (in.bad()) ThrowAt(path, line_number, "read error");
  if (trajectory.empty()) {
    throw std::runtime_error("ReadTum: '" + path +
                             "' contains no poses; expected at least one "
                             "'timestamp tx ty tz qx qy qz qw' line");
  }
  return trajectory;
}

}  // namespace wb
