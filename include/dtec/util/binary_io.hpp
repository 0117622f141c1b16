#pragma once
/// Little-endian binary I/O of scalars, arrays and vectors, for checkpoints.
/// Readers throw std::runtime_error naming what they were reading when the
/// stream ends early or a length is absurd.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <istream>
#include <ostream>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace dtec::bin {

static_assert(std::endian::native == std::endian::little,
              "checkpoints are little-endian and written as the memory holds them");

template <class T>
concept Trivial = std::is_trivially_copyable_v<T>;

template <Trivial T>
void write(std::ostream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
  if (!out) throw std::runtime_error("checkpoint: write failed");
}

template <Trivial T>
T read(std::istream& in, const char* what) {
  T v{};
  in.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!in) throw std::runtime_error(std::string("checkpoint ends inside ") + what);
  return v;
}

template <Trivial T>
void write_vector(std::ostream& out, const std::vector<T>& v) {
  write<std::uint64_t>(out, v.size());
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  if (!out) throw std::runtime_error("checkpoint: write failed");
}

/// Reads a vector written by write_vector; `expected_size` (if not −1)
/// must match, and no vector may exceed `max_size` elements.
template <Trivial T>
std::vector<T> read_vector(std::istream& in, const char* what, long long expected_size = -1,
                           std::uint64_t max_size = 1ULL << 32) {
  const auto n = read<std::uint64_t>(in, what);
  if (n > max_size || (expected_size >= 0 && n != static_cast<std::uint64_t>(expected_size))) {
    throw std::runtime_error(std::string("checkpoint: ") + what + " has " + std::to_string(n) +
                             " entries" +
                             (expected_size >= 0 ? ", expected " + std::to_string(expected_size)
                                                 : std::string(", too many")));
  }
  // Read in chunks of at most 1 MiB, so that memory follows the bytes that
  // are really there: a corrupt length cannot ask for gigabytes up front.
  constexpr std::uint64_t kChunk = std::max<std::uint64_t>(1, (1u << 20) / sizeof(T));
  std::vector<T> v;
  while (v.size() < n) {
    const std::size_t at = v.size();
    const auto take = static_cast<std::size_t>(std::min<std::uint64_t>(kChunk, n - at));
    v.resize(at + take);
    in.read(reinterpret_cast<char*>(v.data() + at), static_cast<std::streamsize>(take * sizeof(T)));
    if (!in) throw std::runtime_error(std::string("checkpoint ends inside ") + what);
  }
  return v;
}

/// Writes a string (length-prefixed).
inline void write_string(std::ostream& out, const std::string& s) {
  write_vector(out, std::vector<char>(s.begin(), s.end()));
}
inline std::string read_string(std::istream& in, const char* what) {
  const auto v = read_vector<char>(in, what, -1, 1ULL << 30);
  return std::string(v.begin(), v.end());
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
