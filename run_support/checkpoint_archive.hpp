// A binary archive for checkpoints: one transfer function per class lists its fields once, and
// the same function writes them (a saving archive) or reads them back (a loading archive), so
// what is saved and what is restored cannot drift apart.
//
//   void transfer(Archive& a, MaterialState& s) { a.io(s.damage); a.io(s.failed); ... }
//
// Values are copied bit for bit (native byte order, IEEE doubles): a checkpoint is read back by
// the same build on the same kind of machine, and a restart is bitwise. Trivially copyable types
// and fixed-size Eigen matrices are copied as bytes; std::vector, std::array, std::pair and
// std::string element by element (a vector of bitwise elements as one block); any other type
// through a transfer(Archive&, T&) found by argument-dependent lookup.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "shared_materials/parameters.hpp"

namespace ringfrag {

template <class T>
struct CopiedAsBytes : std::is_trivially_copyable<T> {};
template <class Scalar, int rows, int cols, int options>
struct CopiedAsBytes<Eigen::Matrix<Scalar, rows, cols, options, rows, cols>>
    : std::bool_constant<(rows > 0 && cols > 0) && std::is_trivially_copyable_v<Scalar>> {};

class Archive {
 public:
  /// An empty archive that io() appends to.
  static Archive saving() { return Archive(std::string(), false); }
  /// An archive that io() reads `bytes` from, in the order they were saved.
  static Archive loading(std::string bytes) { return Archive(std::move(bytes), true); }

  bool is_loading() const { return loading_; }
  const std::string& bytes() const { return bytes_; }

  template <class T>
  void io(T& value) {
    if constexpr (CopiedAsBytes<T>::value) {
      raw(&value, sizeof(T));
    } else {
      transfer(*this, value);  // the type's own field list (argument-dependent lookup)
    }
  }

  template <class T>
  void io(std::vector<T>& values) {
    std::uint64_t n = values.size();
    raw(&n, sizeof n);
    if (loading_) values.resize(checked_count(n, CopiedAsBytes<T>::value ? sizeof(T) : 1));
    if constexpr (CopiedAsBytes<T>::value) {
      if (n > 0) raw(values.data(), n * sizeof(T));
    } else {
      for (T& v : values) io(v);
    }
  }

  template <class T, std::size_t n>
  void io(std::array<T, n>& values) {
    if constexpr (CopiedAsBytes<T>::value) {
      raw(values.data(), n * sizeof(T));
    } else {
      for (T& v : values) io(v);
    }
  }

  template <class A, class B>
  void io(std::pair<A, B>& pair) {
    io(pair.first);
    io(pair.second);
  }

  void io(std::string& text) {
    std::uint64_t n = text.size();
    raw(&n, sizeof n);
    if (loading_) text.resize(checked_count(n, 1));
    if (n > 0) raw(text.data(), n);
  }

  template <class K, class V>
  void io(std::map<K, V>& map) {
    std::vector<std::pair<K, V>> entries(map.begin(), map.end());
    io(entries);
    if (loading_) map = std::map<K, V>(entries.begin(), entries.end());
  }

  /// A loading archive must have been read to its end: anything left over means the saving and
  /// the loading side disagree about the fields.
  void expect_end(const std::string& what) const {
    if (loading_ && position_ != bytes_.size()) {
      throw InputError(what + ": " + std::to_string(bytes_.size() - position_) +
                       " bytes left over after the last field (written by another build?)");
    }
  }

 private:
  Archive(std::string bytes, bool loading) : bytes_(std::move(bytes)), loading_(loading) {}

  void raw(void* data, std::size_t n) {
    if (!loading_) {
      bytes_.append(static_cast<const char*>(data), n);
      return;
    }
    if (n > bytes_.size() - position_) {
      throw InputError("checkpoint: the archive ends before its last field (truncated file?)");
    }
    std::memcpy(data, bytes_.data() + position_, n);
    position_ += n;
  }

  /// Element count of a vector being loaded, checked against the bytes left (a corrupt count
  /// would otherwise allocate without bound).
  std::size_t checked_count(std::uint64_t n, std::size_t element_bytes) const {
    if (n > (bytes_.size() - position_) / std::max<std::size_t>(element_bytes, 1) + 1) {
      throw InputError("checkpoint: a vector claims more elements than the archive holds");
    }
    return static_cast<std::size_t>(n);
  }

  std::string bytes_;
  std::size_t position_ = 0;
  bool loading_;
};

}  // namespace ringfrag
