#pragma once

// CDR (XCDR1, little-endian) encoding of ROS 2 messages, as stored in MCAP
// Message records and rosbag2 .db3 blobs ([foxglove-cdr: CdrWriter.ts]; [dds-xtypes: 7.6.2.1.2]).
//
// A serialised message is the 4-byte encapsulation header 00 01 00 00
// (CDR_LE, options 0) followed by the payload. Every primitive is aligned to
// its own size (1, 2, 4 or 8 bytes; 8-byte types align to 8 in XCDR1),
// measured from the payload start, i.e. from the byte after the header.
// Padding bytes are 0.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace wb {

// Size of the encapsulation header that precedes every CDR payload.
inline constexpr size_t kCdrHeaderSize = 4;

// Appends CDR-encoded values to a growing byte buffer that starts with the
// encapsulation header. Messages call the primitive writers in .msg field
// order; nested messages add no header or padding of their own.
class CdrWriter {
 public:
  CdrWriter();

  void WriteBool(bool value);
  void WriteU8(uint8_t value);
  void WriteI16(int16_t value);
  void WriteU16(uint16_t value);
  void WriteI32(int32_t value);
  void WriteU32(uint32_t value);
  void WriteI64(int64_t value);
  void WriteU64(uint64_t value);
  void WriteF32(float value);
  void WriteF64(double value);
  // uint32 length including the terminating NUL, the bytes, then NUL.
  // Throws if 'value' contains a NUL (it would truncate the string on decode).
  void WriteString(std::string_view value);
  // The uint32 element count that precedes the elements of a T[] sequence.
  void WriteSequenceLength(size_t count);

  // T[N] of a primitive T: the elements only, no count.
  template <typename T, size_t N>
  void WriteFixedArray(const std::array<T, N>& values) {
    for (const T& v : values) WritePrimitive(v);
  }
  // T[] of a primitive T (bool and std::string included): count, then elements.
  template <typename T>
  void WriteSequence(const std::vector<T>& values) {
    WriteSequenceLength(values.size());
    for (const auto& v : values) {
      if constexpr (std::is_same_v<T, bool>) {
        WritePrimitive(static_cast<bool>(v));  // std::vector<bool> yields proxies
      } else {
        WritePrimitive(v);
      }
    }
  }

  // The encoded message: header + payload. Trailing padding is never added
  // (writers need not pad, [dds-xtypes: 7.6.2.1.2]).
  const std::vector<uint8_t>& bytes() const { return buffer_; }
  std::vector<uint8_t> TakeBytes() { return std::move(buffer_); }

 private:
  friend class CdrWriteArchive;

  // Overloads so the templates above dispatch on the element type.
  void WritePrimitive(bool v) { WriteBool(v); }
  void WritePrimitive(uint8_t v) { WriteU8(v); }
  void WritePrimitive(int16_t v) { WriteI16(v); }
  void WritePrimitive(uint16_t v) { WriteU16(v); }
  void WritePrimitive(int32_t v) { WriteI32(v); }
  void WritePrimitive(uint32_t v) { WriteU32(v); }
  void WritePrimitive(int64_t v) { WriteI64(v); }
  void WritePrimitive(uint64_t v) { WriteU64(v); }
  void WritePrimitive(float v) { WriteF32(v); }
  void WritePrimitive(double v) { WriteF64(v); }
  void WritePrimitive(const std::string& v) { WriteString(v); }

  void Align(size_t size);
  void AppendLittleEndian(uint64_t bits, size_t size);

  std::vector<uint8_t> buffer_;
};

// Reads what CdrWriter writes. Every read is bounds-checked; errors throw
// std::runtime_error naming the payload offset, the field type and the
// message size. Trailing bytes after the last field are ignored (some DDS stacks pad to a multiple
// of 4, [dds-xtypes: 7.6.2.1.2]).
class CdrReader {
 public:
  // 'data' must stay alive while the reader is used. Throws unless it starts
  // with the CDR_LE encapsulation header 00 01 00 00.
  CdrReader(const uint8_t* data, size_t size);
  explicit CdrReader(const std::vector<uint8_t>& data) : CdrReader(data.data(), data.size()) {}
  // The reader does not copy: a temporary buffer would dangle.
  explicit CdrReader(std::vector<uint8_t>&& data) = delete;

  bool ReadBool();
  uint8_t ReadU8();
  int16_t ReadI16();
  uint16_t ReadU16();
  int32_t ReadI32();
  uint32_t ReadU32();
  int64_t ReadI64();
  uint64_t ReadU64();
  float ReadF32();
  double ReadF64();
  std::string ReadString();
  // Reads a sequence count and checks that 'count' elements of at least
  // 'min_element_size' bytes can still fit, so a corrupt count cannot cause
  // a huge allocation.
  size_t ReadSequenceLength(size_t min_element_size);

  template <typename T, size_t N>
  void ReadFixedArray(std::array<T, N>& values) {
    for (T& v : values) ReadPrimitive(v);
  }
  template <typename T>
  void ReadSequence(std::vector<T>& values) {
    // Strings take at least 5 bytes (length + NUL), primitives their size.
    constexpr size_t kMinSize = std::is_same_v<T, std::string> ? 5 : sizeof(T);
    values.resize(ReadSequenceLength(kMinSize));
    for (size_t i = 0; i < values.size(); ++i) {
      T v{};
      ReadPrimitive(v);
      values[i] = v;  // (std::vector<bool> has no T& elements)
    }
  }

  // Bytes consumed so far, payload offset (excluding the header).
  size_t payload_offset() const { return offset_ - kCdrHeaderSize; }

 private:
  friend class CdrReadArchive;

  void ReadPrimitive(bool& v) { v = ReadBool(); }
  void ReadPrimitive(uint8_t& v) { v = ReadU8(); }
  void ReadPrimitive(int16_t& v) { v = ReadI16(); }
  void ReadPrimitive(uint16_t& v) { v = ReadU16(); }
  void ReadPrimitive(int32_t& v) { v = ReadI32(); }
  void ReadPrimitive(uint32_t& v) { v = ReadU32(); }
  void ReadPrimitive(int64_t& v) { v = ReadI64(); }
  void ReadPrimitive(uint64_t& v) { v = ReadU64(); }
  void ReadPrimitive(float& v) { v = ReadF32(); }
  void ReadPrimitive(double& v) { v = ReadF64(); }
  void ReadPrimitive(std::string& v) { v = ReadString(); }

  // Skips alignment padding, checks 'size' bytes are available and returns
  // them as a little-endian integer; 'what' names the field type for errors.
  uint64_t ReadLittleEndian(size_t size, const char* what);
  [[noreturn]] void Fail(const std::string& what) const;

  const uint8_t* data_;
  size_t size_;
  size_t offset_ = kCdrHeaderSize;  // absolute offset into data_
};

// The two archives a message's Fields(archive, msg) runs with
// (ros_messages.h), so that a message lists its fields once for writing and
// reading. Each offers Value (a primitive), FixedArray (T[N] of a
// primitive), Sequence (T[] of a primitive) and Messages (T[] of a message
// type, with the smallest encoded size of one element, which bounds a count
// read from the data).
class CdrWriteArchive {
 public:
  explicit CdrWriteArchive(CdrWriter& writer) : writer_(writer) {}

  template <typename T>
  void Value(const T& value) {
    writer_.WritePrimitive(value);
  }
  template <typename T, size_t N>
  void FixedArray(const std::array<T, N>& values) {
    writer_.WriteFixedArray(values);
  }
  template <typename T>
  void Sequence(const std::vector<T>& values) {
    writer_.WriteSequence(values);
  }
  template <typename Msg>
  void Messages(std::vector<Msg>& messages, size_t /*min_element_size*/) {
    writer_.WriteSequenceLength(messages.size());
    for (Msg& m : messages) Fields(*this, m);
  }

 private:
  CdrWriter& writer_;
};

class CdrReadArchive {
 public:
  explicit CdrReadArchive(CdrReader& reader) : reader_(reader) {}

  template <typename T>
  void Value(T& value) {
    reader_.ReadPrimitive(value);
  }
  template <typename T, size_t N>
  void FixedArray(std::array<T, N>& values) {
    reader_.ReadFixedArray(values);
  }
  template <typename T>
  void Sequence(std::vector<T>& values) {
    reader_.ReadSequence(values);
  }
  template <typename Msg>
  void Messages(std::vector<Msg>& messages, size_t min_element_size) {
    messages.resize(reader_.ReadSequenceLength(min_element_size));
    for (Msg& m : messages) Fields(*this, m);
  }

 private:
  CdrReader& reader_;
};

}  // namespace wb
