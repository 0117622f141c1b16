#pragma once
/// Single values of the checkpoint format (archive.hpp) for a caller with no
/// state of its own to visit (a run's header: algorithm, seed, metrics), and
/// the checksum of checkpoint files. Readers throw std::runtime_error
/// "checkpoint: ..." naming what they were reading when the stream ends
/// early or a length is absurd.
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/util/archive.hpp"

namespace dtec::bin {

/// Writes `v` as ArchiveWriter::field does.
template <Trivial T>
void write(std::ostream& out, const T& v) {
  ArchiveWriter(out, "checkpoint").field("value", v);
}

/// Reads a value written by write(); `what` names it in messages.
template <Trivial T>
T read(std::istream& in, const char* what) {
  T v{};
  ArchiveReader(in, "checkpoint").field(what, v);
  return v;
}

/// Writes a vector (length-prefixed).
template <Trivial T>
void write_vector(std::ostream& out, const std::vector<T>& v) {
  ArchiveWriter(out, "checkpoint").field("vector", v);
}

/// Reads a vector written by write_vector; `expected_size` (if not −1)
/// must match, and no vector may exceed `max_size` elements.
template <Trivial T>
std::vector<T> read_vector(std::istream& in, const char* what, long long expected_size = -1,
                           std::uint64_t max_size = 1ULL << 32) {
  std::vector<T> v;
  ArchiveReader(in, "checkpoint")
      .field(what, v, expected_size >= 0 ? exactly(expected_size) : at_most(max_size));
  return v;
}

/// Writes a string (length-prefixed).
inline void write_string(std::ostream& out, const std::string& s) {
  ArchiveWriter(out, "checkpoint").field("string", s);
}
/// Reads a string written by write_string.
inline std::string read_string(std::istream& in, const char* what) {
  std::string s;
  ArchiveReader(in, "checkpoint").field(what, s);
  return s;
}

/// FNV-1a 64-bit checksum.
inline std::uint64_t fnv1a64(std::string_view data) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : data) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace dtec::bin
