#pragma once
// Little-endian binary I/O of scalars and arrays for the replay checkpoints.
// Private to the replay module.
#include <bit>
#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace dtec::replay::binary {

template <typename T>
using Bits = std::conditional_t<sizeof(T) == 8, std::uint64_t,
                                std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint8_t>>;

template <typename T>
void write_array(std::ostream& os, std::span<const T> values) {
  static_assert(std::is_arithmetic_v<T> && (sizeof(T) == 1 || sizeof(T) == 4 || sizeof(T) == 8));
  if constexpr (std::endian::native == std::endian::little) {
    // Already the file layout: one block write.
    os.write(reinterpret_cast<const char*>(values.data()),
             static_cast<std::streamsize>(values.size_bytes()));
  } else {
    for (const T v : values) {
      const auto bits = std::bit_cast<Bits<T>>(v);
      char bytes[sizeof(T)];
      for (std::size_t b = 0; b < sizeof(T); ++b) bytes[b] = static_cast<char>(bits >> (8 * b));
      os.write(bytes, sizeof(T));
    }
  }
  if (!os) throw std::runtime_error("replay checkpoint: write failed");
}

template <typename T>
void read_array(std::istream& is, std::span<T> values, const char* what) {
  static_assert(std::is_arithmetic_v<T> && (sizeof(T) == 1 || sizeof(T) == 4 || sizeof(T) == 8));
  if constexpr (std::endian::native == std::endian::little) {
    is.read(reinterpret_cast<char*>(values.data()),
            static_cast<std::streamsize>(values.size_bytes()));
  } else {
    for (T& v : values) {
      unsigned char bytes[sizeof(T)];
      is.read(reinterpret_cast<char*>(bytes), sizeof(T));
      Bits<T> bits = 0;
      for (std::size_t b = 0; b < sizeof(T); ++b) bits |= static_cast<Bits<T>>(bytes[b]) << (8 * b);
      v = std::bit_cast<T>(bits);
    }
  }
  if (!is) throw std::runtime_error(std::string("replay checkpoint: stream ends inside ") + what);
}

template <typename T>
void write(std::ostream& os, T value) {
  write_array(os, std::span<const T>(&value, 1));
}

template <typename T>
T read(std::istream& is, const char* what) {
  T value{};
  read_array(is, std::span<T>(&value, 1), what);
  return value;
}

/// Reads a u64 and throws unless it equals `expected`.
inline void expect_u64(std::istream& is, std::uint64_t expected, const char* what) {
  const auto got = read<std::uint64_t>(is, what);
  if (got != expected)
    throw std::runtime_error(std::string("replay checkpoint: ") + what + " is " +
                             std::to_string(got) + ", expected " + std::to_string(expected));
}

}  // namespace dtec::replay::binary
