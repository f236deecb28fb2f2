#pragma once
// Helpers for the idlc C layouts, called by the generated Cyclone glue: borrowing strings and
// sequences for a write, copying them out of a loaned sample.
//
// A borrowed C struct points into the vendor-neutral sample (strings, sequence buffers:
// _release false, so Cyclone never frees them) and into a Scratch (what the sample has no
// storage for: the C structs of a sequence of structs, the char* of a sequence of strings, the
// bools of a std::vector<bool>). Both must outlive the one dds_write the struct is for.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "../wire_bounds.hpp"

namespace overwatch::dds::cyclone::wire {

using dds::wire::CheckSize;

// Storage for the borrowed parts of one C sample that have no home in the input. Empty (no
// allocation) for types without sequences of structs, strings or booleans.
class Scratch {
 public:
  // n value-initialized (zeroed) elements, valid as long as this Scratch.
  template <class E>
  E* Allocate(std::size_t n) {
    auto block = std::make_unique<Block<E>>(n);
    E* items = block->items.get();
    blocks_.push_back(std::move(block));
    return items;
  }

 private:
  struct BlockBase {
    virtual ~BlockBase() = default;
  };
  template <class E>
  struct Block : BlockBase {
    explicit Block(std::size_t n) : items(std::make_unique<E[]>(n)) {}
    std::unique_ptr<E[]> items;  // not std::vector: std::vector<bool> has no bool array
  };
  std::vector<std::unique_ptr<BlockBase>> blocks_;
};

// Cyclone only reads a sample while writing it: the const_casts never lead to a write.
inline char* Borrow(const std::string& s) { return const_cast<char*>(s.c_str()); }

// Points seq at buffer[0, size) without giving it away.
template <class Seq, class E>
void Lend(Seq& seq, E* buffer, std::size_t size) {
  seq._maximum = static_cast<std::uint32_t>(size);
  seq._length = static_cast<std::uint32_t>(size);
  seq._buffer = size > 0 ? buffer : nullptr;
  seq._release = false;
}

template <class Seq, class E>
void Borrow(const std::vector<E>& v, Seq& seq) {
  Lend(seq, const_cast<E*>(v.data()), v.size());
}

// std::vector<bool> is packed: its values are copied to scratch.
template <class Seq>
void BorrowBools(const std::vector<bool>& v, Seq& seq, Scratch& scratch) {
  bool* buffer = scratch.Allocate<bool>(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) buffer[i] = v[i];
  Lend(seq, buffer, v.size());
}

template <class Seq>
void BorrowStrings(const std::vector<std::string>& v, Seq& seq, Scratch& scratch) {
  char** buffer = scratch.Allocate<char*>(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) buffer[i] = Borrow(v[i]);
  Lend(seq, buffer, v.size());
}

// Zeroed C structs for a sequence of size structs, lent to seq; the caller fills them.
template <class Seq>
auto Allocate(Seq& seq, std::size_t size, Scratch& scratch) {
  using E = std::remove_pointer_t<decltype(seq._buffer)>;
  E* buffer = scratch.Allocate<E>(size);
  Lend(seq, buffer, size);
  return buffer;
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

template <class Seq>
void CopyStrings(const Seq& seq, std::vector<std::string>& v) {
  v.resize(seq._length);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = Copy(seq._buffer[i]);
}

// A string<N> member is char[N + 1].
template <std::size_t M>
void CopyBounded(const std::string& in, char (&out)[M], const char* field) {
  dds::wire::CheckLength(in.size(), M - 1, field);
  std::memcpy(out, in.data(), in.size());
  out[in.size()] = '\0';
}

template <std::size_t M>
std::string CopyBounded(const char (&in)[M]) {
  return std::string(in, strnlen(in, M));
}

}  // namespace overwatch::dds::cyclone::wire
