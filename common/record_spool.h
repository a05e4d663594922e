#pragma once

// An append-only sequence of fixed-size records kept in an anonymous
// temporary file (in TMPDIR, else /tmp; unlinked at once), read back from the
// start as often as needed. Per-frame data of a long run (every frame's poses,
// for the optimised trajectory and the metrics) lives here rather than in
// memory, so it does not grow a replay's memory (a 1 km run has 537 588
// frames). It sits in slam/ because the estimators spool their per-frame
// poses; replay/ (which depends on slam/) uses it for its own.

#include <Eigen/Geometry>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace wb {

template <typename Record>
class RecordSpool {
  static_assert(std::is_trivially_copyable<Record>::value, "records are written and read as bytes");

 public:
  // Records buffered in memory before they go to the file.
  static constexpr size_t kBlockRecords = 4096;

  // `what` names the data in error messages ("frame poses").
  explicit RecordSpool(std::string what) : what_(std::move(what)), file_(nullptr, &std::fclose) {
    const char* tmpdir = std::getenv("TMPDIR");
    const std::string dir = tmpdir != nullptr && *tmpdir != '\0' ? tmpdir : "/tmp";
    std::string path = dir + "/whiskerbench-spool-XXXXXX";
    const int fd = mkstemp(path.data());
    if (fd < 0) Fail("cannot create a temporary file in '" + dir + "' (TMPDIR): " + std::strerror(errno));
    unlink(path.c_str());  // the file goes when it is closed, however the program ends
    file_.reset(fdopen(fd, "w+b"));
    if (file_ == nullptr) {
      close(fd);
      Fail("cannot open the temporary file in '" + dir + "'");
    }
    block_.reserve(kBlockRecords);
  }

  void Append(const Record& record) {
    block_.push_back(record);
    if (block_.size() == kBlockRecords) Flush();
    ++size_;
  }

  size_t size() const { return size_; }

  // Reads the records in order, from the start; appending may go on after it.
  class Reader {
   public:
    // False after the last record.
    bool Next(Record* record) {
      if (index_ == block_.size()) {
        if (read_ == spool_->size_) return false;
        Load();
      }
      *record = block_[index_++];
      ++read_;
      return true;
    }

   private:
    friend class RecordSpool;
    explicit Reader(const RecordSpool* spool) : spool_(spool) {}
    void Load() {
      spool_->ReadRange(read_, std::min(kBlockRecords, spool_->size_ - read_), &block_);
      index_ = 0;
    }
    const RecordSpool* spool_;
    std::vector<Record> block_;
    size_t index_ = 0;
    size_t read_ = 0;  // records handed out so far
  };

  // One reader at a time: the readers, ReadRange and Append share the file position.
  Reader Read() const { return Reader(this); }

  // Calls visit(record) for every record, in order.
  template <typename Visit>
  void ForEach(Visit&& visit) const {
    Reader reader = Read();
    for (Record record; reader.Next(&record);) visit(record);
  }

  // Records [first, first + count) into `out` (replacing its contents); the
  // records still in memory are written first.
  void ReadRange(size_t first, size_t count, std::vector<Record>* out) const {
    if (first + count > size_) {
      Fail("records " + std::to_string(first) + " + " + std::to_string(count) + " asked of " + std::to_string(size_));
    }
    Flush();
    out->resize(count);
    if (count == 0) return;
    if (std::fseek(file_.get(), static_cast<long>(first * sizeof(Record)), SEEK_SET) != 0 ||
        std::fread(out->data(), sizeof(Record), count, file_.get()) != count) {
      Fail("cannot read records " + std::to_string(first) + " + " + std::to_string(count) + " back");
    }
  }

 private:
  void Flush() const {
    if (block_.empty()) return;
    if (std::fseek(file_.get(), 0, SEEK_END) != 0 ||
        std::fwrite(block_.data(), sizeof(Record), block_.size(), file_.get()) != block_.size() ||
        std::fflush(file_.get()) != 0) {
      Fail("cannot write " + std::to_string(block_.size()) + " records (is the disk full?)");
    }
    block_.clear();
  }
  [[noreturn]] void Fail(const std::string& why) const {
    throw std::runtime_error("temporary spool of " + what_ + ": " + why);
  }

  std::string what_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  mutable std::vector<Record> block_;  // appended, not yet in the file
  size_t size_ = 0;
};

// An Isometry3d as the 12 numbers of its [R t] block, column-major: exact, and
// trivially copyable.
struct PoseRecord {
  double rt[12];
};

inline PoseRecord ToPoseRecord(const Eigen::Isometry3d& T) {
  PoseRecord r;
  Eigen::Map<Eigen::Matrix<double, 3, 4>>(r.rt) = T.affine();
  return r;
}

inline Eigen::Isometry3d FromPoseRecord(const PoseRecord& r) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.affine() = Eigen::Map<const Eigen::Matrix<double, 3, 4>>(r.rt);
  return T;
}

}  // namespace wb
