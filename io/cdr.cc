#include "io/cdr.h"

#include <cstring>
#include <limits>
#include <stdexcept>

namespace wb {

CdrWriter::CdrWriter() {
  // Encapsulation CDR_LE (0x0001) and options 0 [dds-xtypes: 7.6.2.1.2].
  buffer_ = {0x00, 0x01, 0x00, 0x00};
}

void CdrWriter::Align(size_t size) {
  // Alignment is relative to the payload start, not to the buffer start.
  const size_t misalignment = (buffer_.size() - kCdrHeaderSize) % size;
  if (misalignment != 0) buffer_.insert(buffer_.end(), size - misalignment, 0);
}

void CdrWriter::AppendLittleEndian(uint64_t bits, size_t size) {
  Align(size);
  for (size_t i = 0; i < size; ++i) buffer_.push_back(static_cast<uint8_t>(bits >> (8 * i)));
}

void CdrWriter::WriteBool(bool value) { buffer_.push_back(value ? 1 : 0); }
void CdrWriter::WriteU8(uint8_t value) { buffer_.push_back(value); }
void CdrWriter::WriteI16(int16_t value) { AppendLittleEndian(static_cast<uint16_t>(value), 2); }
void CdrWriter::WriteU16(uint16_t value) { AppendLittleEndian(value, 2); }
void CdrWriter::WriteI32(int32_t value) { AppendLittleEndian(static_cast<uint32_t>(value), 4); }
void CdrWriter::WriteU32(uint32_t value) { AppendLittleEndian(value, 4); }
void CdrWriter::WriteI64(int64_t value) { AppendLittleEndian(static_cast<uint64_t>(value), 8); }
void CdrWriter::WriteU64(uint64_t value) { AppendLittleEndian(value, 8); }

void CdrWriter::WriteF32(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  AppendLittleEndian(bits, 4);
}

void CdrWriter::WriteF64(double value) {
  uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  AppendLittleEndian(bits, 8);
}

void CdrWriter::WriteString(std::string_view value) {
  if (value.find('\0') != std::string_view::npos) {
    throw std::runtime_error(
        "CdrWriter: string contains a NUL byte; CDR strings are NUL-terminated");
  }
  WriteSequenceLength(value.size() + 1);  // the length counts the NUL
  buffer_.insert(buffer_.end(), value.begin(), value.end());
  buffer_.push_back(0);
}

void CdrWriter::WriteSequenceLength(size_t count) {
  if (count > std::numeric_limits<uint32_t>::max()) {
    throw std::runtime_error("CdrWriter: sequence or string of " + std::to_string(count) +
                             " elements exceeds the uint32 length field");
  }
  WriteU32(static_cast<uint32_t>(count));
}

CdrReader::CdrReader(const uint8_t* data, size_t size) : data_(data), size_(size) {
  if (size < kCdrHeaderSize || data[0] != 0x00 || data[1] != 0x01 || data[2] != 0x00 ||
      data[3] != 0x00) {
    throw std::runtime_error("CdrReader: message of " + std::to_string(size) +
                             " bytes does not start with the CDR_LE encapsulation header "
                             "00 01 00 00");
  }
}

void CdrReader::Fail(const std::string& what) const {
  throw std::runtime_error("CdrReader: at payload offset " + std::to_string(payload_offset()) +
                           " of a " + std::to_string(size_) + "-byte message: " + what);
}

uint64_t CdrReader::ReadLittleEndian(size_t size, const char* what) {
  const size_t misalignment = payload_offset() % size;
  const size_t padding = misalignment == 0 ? 0 : size - misalignment;
  if (size_ - offset_ < padding + size) {
    Fail(std::string("need ") + std::to_string(padding + size) + " bytes for " + what +
         " but only " + std::to_string(size_ - offset_) + " remain");
  }
  offset_ += padding;
  uint64_t bits = 0;
  for (size_t i = 0; i < size; ++i) bits |= static_cast<uint64_t>(data_[offset_ + i]) << (8 * i);
  offset_ += size;
  return bits;
}

bool CdrReader::ReadBool() {
  const uint8_t v = ReadU8();
  if (v > 1) Fail("bool byte is " + std::to_string(v) + ", expected 0 or 1");
  return v == 1;
}
uint8_t CdrReader::ReadU8() { return static_cast<uint8_t>(ReadLittleEndian(1, "uint8")); }
int16_t CdrReader::ReadI16() { return static_cast<int16_t>(ReadLittleEndian(2, "int16")); }
uint16_t CdrReader::ReadU16() { return static_cast<uint16_t>(ReadLittleEndian(2, "uint16")); }
int32_t CdrReader::ReadI32() { return static_cast<int32_t>(ReadLittleEndian(4, "int32")); }
uint32_t CdrReader::ReadU32() { return static_cast<uint32_t>(ReadLittleEndian(4, "uint32")); }
int64_t CdrReader::ReadI64() { return static_cast<int64_t>(ReadLittleEndian(8, "int64")); }
uint64_t CdrReader::ReadU64() { return ReadLittleEndian(8, "uint64"); }

float CdrReader::ReadF32() {
  const auto bits = static_cast<uint32_t>(ReadLittleEndian(4, "float32"));
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

double CdrReader::ReadF64() {
  const uint64_t bits = ReadLittleEndian(8, "float64");
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::string CdrReader::ReadString() {
  const uint32_t length = ReadU32();
  if (length == 0) Fail("string length is 0, expected at least 1 (the NUL)");
  if (size_ - offset_ < length) {
    Fail("string of length " + std::to_string(length) + " but only " +
         std::to_string(size_ - offset_) + " bytes remain");
  }
  if (data_[offset_ + length - 1] != 0) Fail("string is not NUL-terminated");
  std::string value(reinterpret_cast<const char*>(data_ + offset_), length - 1);
  offset_ += length;
  return value;
}

size_t CdrReader::ReadSequenceLength(size_t min_element_size) {
  const uint32_t count = ReadU32();
  if (static_cast<uint64_t>(count) * min_element_size > size_ - offset_) {
    Fail("sequence count " + std::to_string(count) + " cannot fit in the " +
         std::to_string(size_ - offset_) + " remaining bytes");
  }
  return count;
}

}  // namespace wb
