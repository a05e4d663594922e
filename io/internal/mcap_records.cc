#include "io/internal/mcap_records.h"

#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace wb::internal {

McapFormatError::McapFormatError(const std::string& path, uint64_t offset, const std::string& what)
    : std::runtime_error("McapReader: '" + path + "' at byte offset " + std::to_string(offset) + ": " +
                         what),
      offset_(offset),
      what_only_(what) {}

void FailAt(const std::string& path, uint64_t offset, const std::string& what) {
  throw McapFormatError(path, offset, what);
}

std::string Hex(uint64_t value) {
  std::ostringstream s;
  s << "0x" << std::hex << value;
  return s.str();
}

uint32_t Crc32(uint32_t crc, const uint8_t* data, size_t size) {
  return static_cast<uint32_t>(crc32_z(crc, data, size));
}

std::string FieldReader::String(const char* field) {
  const uint32_t length = U32(field);
  Need(length, field);
  std::string s(reinterpret_cast<const char*>(data_ + pos_), length);
  pos_ += length;
  return s;
}

FieldReader FieldReader::Sub(const char* field) {
  const uint32_t length = U32(field);
  Need(length, field);
  FieldReader sub(path_, data_ + pos_, length, file_offset_ + pos_);
  pos_ += length;
  return sub;
}

std::map<std::string, std::string> FieldReader::StringMap(const char* field) {
  FieldReader entries = Sub(field);
  std::map<std::string, std::string> map;
  while (entries.remaining() > 0) {
    const uint64_t at = entries.file_offset();
    std::string key = entries.String(field);
    if (!map.emplace(std::move(key), entries.String(field)).second) {
      FailAt(path_, at, std::string("duplicate key in ") + field);
    }
  }
  return map;
}

std::map<uint16_t, uint64_t> FieldReader::U16U64Map(const char* field) {
  FieldReader entries = Sub(field);
  std::map<uint16_t, uint64_t> map;
  while (entries.remaining() > 0) {
    const uint64_t at = entries.file_offset();
    const uint16_t key = entries.U16(field);
    if (!map.emplace(key, entries.U64(field)).second) {
      FailAt(path_, at, std::string("duplicate key ") + std::to_string(key) + " in " + field);
    }
  }
  return map;
}

void FieldReader::Need(uint64_t n, const char* field) const {
  if (remaining() < n) {
    FailAt(path_, file_offset(),
           std::string("record truncated: ") + field + " needs " + std::to_string(n) +
               " bytes but only " + std::to_string(remaining()) + " remain in the record");
  }
}

uint64_t FieldReader::Le(int size, const char* field) {
  Need(size, field);
  uint64_t v = 0;
  for (int i = 0; i < size; ++i) v |= static_cast<uint64_t>(data_[pos_ + i]) << (8 * i);
  pos_ += size;
  return v;
}

McapFile::McapFile(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  if (!in_) FailAt(path, 0, std::string("cannot open for reading: ") + std::strerror(errno));
  in_.seekg(0, std::ios::end);
  size_ = static_cast<uint64_t>(in_.tellg());
}

std::vector<uint8_t> McapFile::Read(uint64_t offset, uint64_t size) {
  if (offset > size_ || size > size_ - offset) {
    FailAt(path_, offset,
           "reading " + std::to_string(size) + " bytes runs past the end of the " +
               std::to_string(size_) + "-byte file");
  }
  std::vector<uint8_t> bytes(size);
  in_.seekg(static_cast<std::streamoff>(offset));
  in_.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!in_) FailAt(path_, offset, "read error");
  return bytes;
}

McapSchema ParseSchema(FieldReader& r) {
  McapSchema s;
  s.id = r.U16("schema id");
  s.name = r.String("schema name");
  s.encoding = r.String("schema encoding");
  s.data = r.String("schema data");
  return s;
}

McapChannel ParseChannel(FieldReader& r) {
  McapChannel c;
  c.id = r.U16("channel id");
  c.schema_id = r.U16("channel schema_id");
  c.topic = r.String("channel topic");
  c.message_encoding = r.String("channel message_encoding");
  c.metadata = r.StringMap("channel metadata");
  return c;
}

}  // namespace wb::internal
