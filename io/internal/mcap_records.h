#pragma once

// Reading MCAP records for McapReader: the error form every check uses,
// bounds-checked field decoding, random-access file reads and the record
// kinds both the data and the summary section hold (Schema, Channel)
// [mcap-spec: File Structure, Records].

#include <cstdint>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/mcap_reader.h"

namespace wb::internal {

// What FailAt throws: a std::runtime_error whose what() is
// "McapReader: '<path>' at byte offset <offset>: <what>" (mcap_reader.h), with
// its parts kept, so that an error inside decompressed chunk records can be
// re-placed at the chunk's file offset.
class McapFormatError : public std::runtime_error {
 public:
  McapFormatError(const std::string& path, uint64_t offset, const std::string& what);
  uint64_t offset() const { return offset_; }
  const std::string& what_only() const { return what_only_; }

 private:
  uint64_t offset_;
  std::string what_only_;
};

[[noreturn]] void FailAt(const std::string& path, uint64_t offset, const std::string& what);

std::string Hex(uint64_t value);

uint32_t Crc32(uint32_t crc, const uint8_t* data, size_t size);

// Bounds-checked little-endian decoder over one record's content. Offsets in
// errors are absolute file offsets (in an uncompressed chunk a record has an
// exact file offset too; in a compressed one, offsets count from the start of
// its decompressed records).
class FieldReader {
 public:
  FieldReader(const std::string& path, const uint8_t* data, uint64_t size, uint64_t file_offset)
      : path_(path), data_(data), size_(size), file_offset_(file_offset) {}

  uint8_t U8(const char* field) { return static_cast<uint8_t>(Le(1, field)); }
  uint16_t U16(const char* field) { return static_cast<uint16_t>(Le(2, field)); }
  uint32_t U32(const char* field) { return static_cast<uint32_t>(Le(4, field)); }
  uint64_t U64(const char* field) { return Le(8, field); }

  // u32 byte length + bytes (MCAP String, and the Schema's data field).
  std::string String(const char* field);
  // u32 byte length, then that many bytes as a nested reader (Map, Array).
  FieldReader Sub(const char* field);
  std::map<std::string, std::string> StringMap(const char* field);
  std::map<uint16_t, uint64_t> U16U64Map(const char* field);

  const uint8_t* current() const { return data_ + pos_; }
  uint64_t remaining() const { return size_ - pos_; }
  uint64_t file_offset() const { return file_offset_ + pos_; }

 private:
  void Need(uint64_t n, const char* field) const;
  uint64_t Le(int size, const char* field);

  const std::string& path_;
  const uint8_t* data_;
  uint64_t size_;
  uint64_t file_offset_;
  uint64_t pos_ = 0;
};

// Random-access reads with short-read detection.
class McapFile {
 public:
  explicit McapFile(const std::string& path);
  uint64_t size() const { return size_; }
  std::vector<uint8_t> Read(uint64_t offset, uint64_t size);

 private:
  const std::string& path_;
  std::ifstream in_;
  uint64_t size_ = 0;
};

McapSchema ParseSchema(FieldReader& r);
McapChannel ParseChannel(FieldReader& r);

}  // namespace wb::internal
