#include "io/internal/dataset_header.h"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <vector>

#include "io/internal/dataset_format.h"
#include "io/internal/dataset_reading.h"

namespace wb::internal {
namespace {

using dataset_format::kReservedMetadataKeys;
using dataset_format::WhiskerFrameId;

constexpr int kFormatVersion = dataset_format::kVersion;  // the layout this reader understands

std::string Quoted(const std::string& s) { return "'" + s + "'"; }

// The string member 'field' of a JSON object, nullopt if absent or not a string.
std::optional<std::string> StringField(const nlohmann::json& object, const char* field) {
  const auto it = object.find(field);
  if (it == object.end() || !it->is_string()) return std::nullopt;
  return it->get<std::string>();
}

class HeaderParser {
 public:
  HeaderParser(const std::string& path, const std::map<std::string, std::string>& entries)
      : path_(path), entries_(entries) {}

  DatasetHeader Parse() const {
    DatasetHeader h;
    // The version first: a newer layout may have different keys.
    const std::string& version = Get("format_version");
    if (version != std::to_string(kFormatVersion)) {
      FailKey("format_version", "is " + Quoted(version),
              std::to_string(kFormatVersion) + " (the only format version this reader knows)");
    }
    h.format_version = kFormatVersion;
    h.seed = Integer<uint64_t>("seed");
    h.track = Get("track");
    h.loops = Integer<int>("loops");
    if (h.loops < 0) FailKey("loops", "is " + Get("loops"), "a count >= 0");
    h.sensor_rate_hz = PositiveNumber<double>("sensor_rate_hz");
    h.library = Get("library");
    if (h.library.empty()) FailKey("library", "is empty", "the writer's name and version");
    h.hall_lsb_mT = PositiveNumber<float>("hall_lsb_mT");
    h.mounts = Layout();
    for (const auto& [key, value] : entries_) {
      if (key == "parameters") {
        const nlohmann::json parameters = nlohmann::json::parse(value, nullptr, false);
        if (!parameters.is_object())
          FailKey(key, "is not a JSON object", "the simulation options as JSON");
        h.parameters_json = value;
      } else if (!IsReserved(key)) {
        h.metadata.emplace(key, value);
      }
    }
    return h;
  }

 private:
  [[noreturn]] void FailKey(const std::string& key, const std::string& what,
                            const std::string& expected) const {
    throw std::runtime_error("DatasetReader: '" + path_ + "': metadata 'whiskerbench' key '" + key +
                             "' " + what + ": expected " + expected);
  }

  static bool IsReserved(const std::string& key) {
    for (const char* reserved : kReservedMetadataKeys)
      if (key == reserved) return true;
    return false;
  }

  const std::string& Get(const std::string& key) const {
    const auto it = entries_.find(key);
    if (it == entries_.end()) FailKey(key, "is missing", "it in every whiskerbench dataset");
    return it->second;
  }

  template <typename T>
  T Integer(const std::string& key) const {
    const std::string& text = Get(key);
    T value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size())
      FailKey(key, "is " + Quoted(text), "a decimal integer");
    return value;
  }

  template <typename T>
  T PositiveNumber(const std::string& key) const {
    const std::string& text = Get(key);
    // nlohmann parses the writer's shortest round-trip text back exactly.
    const nlohmann::json number = nlohmann::json::parse(text, nullptr, false);
    const T value = number.is_number() ? number.get<T>() : T{0};
    if (!(value > 0) || !std::isfinite(value))
      FailKey(key, "is " + Quoted(text), "a finite positive decimal number");
    return value;
  }

  std::array<WhiskerMount, kNumWhiskers> Layout() const {
    const std::string key = "whisker_layout";
    const nlohmann::json layout = nlohmann::json::parse(Get(key), nullptr, false);
    if (layout.is_discarded()) FailKey(key, "is not valid JSON", "a JSON object (docs/dataset.md)");
    if (!layout.is_object() || StringField(layout, "parent_frame_id") != "base_link")
      FailKey(key, "has no parent_frame_id \"base_link\"", "whisker mounts in base_link");
    const auto whiskers = layout.find("whiskers");
    if (whiskers == layout.end() || !whiskers->is_array() || whiskers->size() != kNumWhiskers)
      FailKey(key, "has no array 'whiskers' of " + std::to_string(kNumWhiskers) + " entries",
              "one entry per whisker");

    std::array<WhiskerMount, kNumWhiskers> mounts;
    for (int i = 0; i < kNumWhiskers; ++i) {
      const nlohmann::json& w = (*whiskers)[i];
      const std::string where = "whiskers[" + std::to_string(i) + "]";
      if (!w.is_object()) FailKey(key, where + " is not an object", "a whisker entry");
      const auto integer = [&](const char* field, int expected) {
        const auto it = w.find(field);
        if (it == w.end() || !it->is_number_integer() || it->get<int>() != expected)
          FailKey(key, where + "." + field + " is not " + std::to_string(expected),
                  "whisker index = array * 8 + column, in index order");
      };
      integer("index", i);
      integer("array", ArrayOf(i));
      integer("column", ColumnOf(i));
      if (StringField(w, "frame_id") != WhiskerFrameId(i))
        FailKey(key, where + ".frame_id is not \"" + WhiskerFrameId(i) + "\"", "whisker_NN");
      const auto numbers = [&](const char* field, size_t count) {
        std::vector<double> values;
        const auto it = w.find(field);
        if (it != w.end() && it->is_array() && it->size() == count) {
          for (const nlohmann::json& v : *it)
            if (v.is_number() && std::isfinite(v.get<double>())) values.push_back(v.get<double>());
        }
        if (values.size() != count)
          FailKey(key, where + "." + field + " is missing or malformed",
                  "an array of " + std::to_string(count) + " finite numbers");
        return values;
      };
      const std::vector<double> t = numbers("translation_m", 3);
      const std::vector<double> q = numbers("rotation_xyzw", 4);
      const std::optional<Eigen::Matrix3d> R = RotationOf(q[0], q[1], q[2], q[3]);
      if (!R) FailKey(key, where + ".rotation_xyzw is not a unit quaternion", "|q| = 1");
      mounts[i].T_robot_whisker.linear() = *R;
      mounts[i].T_robot_whisker.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
      const auto mast = w.find("mast_length_m");
      if (mast == w.end() || !mast->is_number() || !(mast->get<double>() > 0) ||
          !std::isfinite(mast->get<double>()))
        FailKey(key, where + ".mast_length_m is missing or not positive", "the mast length [m]");
      mounts[i].mast_length_m = mast->get<double>();
    }
    return mounts;
  }

  const std::string& path_;
  const std::map<std::string, std::string>& entries_;
};

}  // namespace

DatasetHeader ParseDatasetHeader(const std::string& path,
                                 const std::map<std::string, std::string>& entries) {
  return HeaderParser(path, entries).Parse();
}

}  // namespace wb::internal
