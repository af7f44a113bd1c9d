#pragma once
// Little-endian byte writing and bounds-checked reading, shared by the SceneContexts encoding
// (scene_index_codec.cpp) and the index's BLOB columns (scene_index.cpp). Internal.
#include <pcl/ibs/analysis/scene_index.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace pcl {
namespace ibs {
namespace index_bytes {

static_assert(sizeof(float) == 4, "float32 expected");

/** Appends values in little-endian order (this code targets little-endian hosts: x86-64,
 * aarch64; a big-endian host would need byte swaps here and nowhere else). */
class Writer {
public:
  template <typename T>
  void put(T value) {
    static_assert(std::is_arithmetic<T>::value, "numbers only");
    const char* p = reinterpret_cast<const char*>(&value);
    bytes_.append(p, sizeof(T));
  }
  void putString(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  /** Count, then the values as T. */
  template <typename T, typename U>
  void putVector(const std::vector<U>& v) {
    put<std::uint64_t>(v.size());
    for (const auto& x : v)
      put<T>(static_cast<T>(x));
  }
  std::string& bytes() { return bytes_; }

private:
  std::string bytes_;
};

class Reader {
public:
  Reader(const char* data, std::size_t size, const char* what)
      : data_(data), size_(size), what_(what) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, data_ + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string getString() {
    const std::uint64_t n = get<std::uint64_t>();
    need(n);
    std::string s(data_ + at_, n);
    at_ += n;
    return s;
  }
  template <typename T, typename U>
  std::vector<U> getVector() {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > (size_ - at_) / sizeof(T))
      fail();
    std::vector<U> v(n);
    for (auto& x : v)
      x = static_cast<U>(get<T>());
    return v;
  }
  bool atEnd() const { return at_ == size_; }
  [[noreturn]] void fail() const {
    throw IndexError(std::string(what_) + " is truncated or malformed");
  }

private:
  void need(std::uint64_t n) const {
    if (n > size_ - at_)
      fail();
  }
  const char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
  const char* what_;
};

/** A BLOB column of raw T values (no count: the BLOB's length says it). */
template <typename T, typename U>
std::string toBlob(const std::vector<U>& v) {
  Writer w;
  for (const auto& x : v)
    w.put<T>(static_cast<T>(x));
  return std::move(w.bytes());
}
template <typename T, typename U>
std::vector<U> fromBlob(const void* data, std::size_t size, const char* what) {
  if (size % sizeof(T) != 0)
    throw IndexError(std::string(what) + " has a length that is not a multiple of " +
                     std::to_string(sizeof(T)));
  Reader r(static_cast<const char*>(data), size, what);
  std::vector<U> v(size / sizeof(T));
  for (auto& x : v)
    x = static_cast<U>(r.get<T>());
  return v;
}

} // namespace index_bytes
} // namespace ibs
} // namespace pcl

namespace pcl {
namespace ibs {
namespace index_bytes {

/** The float parts of a descriptor in the order both encodings store them (the column names of
 * the relations table). */
struct DescriptorPart {
  const char* column;
  std::vector<float> RelationDescriptor::*member;
};
inline const std::vector<DescriptorPart>& descriptorParts() {
  static const std::vector<DescriptorPart> parts = {
      {"shape", &RelationDescriptor::shape},
      {"direction", &RelationDescriptor::direction},
      {"distance", &RelationDescriptor::distance},
      {"betti", &RelationDescriptor::betti},
      {"dis", &RelationDescriptor::dis},
      {"box", &RelationDescriptor::box},
      {"dis_signed", &RelationDescriptor::dis_signed}};
  return parts;
}

} // namespace index_bytes
} // namespace ibs
} // namespace pcl
