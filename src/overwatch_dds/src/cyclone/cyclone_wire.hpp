#pragma once
// Helpers for the idlc C layouts: borrowing strings and sequences for a write, copying them
// out of a loaned sample.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "overwatch/dds/errors.hpp"

namespace overwatch::dds::cyclone::wire {

// Cyclone only reads a sample while writing it: the const_casts never lead to a write.
inline char* Borrow(const std::string& s) { return const_cast<char*>(s.c_str()); }

template <class Seq, class E>
void Borrow(const std::vector<E>& v, Seq& seq) {
  seq._maximum = static_cast<std::uint32_t>(v.size());
  seq._length = static_cast<std::uint32_t>(v.size());
  seq._buffer = const_cast<E*>(v.data());
  seq._release = false;
}

inline std::string Copy(const char* s) { return s != nullptr ? std::string(s) : std::string(); }

template <class Seq, class E>
void Copy(const Seq& seq, std::vector<E>& v) {
  if (seq._length == 0) {
    v.clear();
    return;
  }
  v.assign(seq._buffer, seq._buffer + seq._length);
}

// A string<N> member is char[N + 1].
template <std::size_t M>
void CopyBounded(const std::string& in, char (&out)[M], const char* field) {
  constexpr std::size_t kBound = M - 1;
  if (in.size() > kBound) {
    throw InvalidSampleError(std::string(field) + ": " + std::to_string(in.size()) +
                             " characters, at most " + std::to_string(kBound));
  }
  std::memcpy(out, in.data(), in.size());
  out[in.size()] = '\0';
}

template <std::size_t M>
std::string CopyBounded(const char (&in)[M]) {
  return std::string(in, strnlen(in, M));
}

}  // namespace overwatch::dds::cyclone::wire
