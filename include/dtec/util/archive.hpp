#pragma once
/// The binary format of checkpoints, described once per component. A
/// component lists its state as named fields in one function template,
///   template <class A, class Self> static void visit_state(A& a, Self& self);
/// called with an ArchiveWriter and a const Self to save, and with an
/// ArchiveReader and a mutable Self to load, so that what is written and
/// what is read cannot drift apart. Both archives have the same interface.
///
/// Layout: a value is its little-endian memory image; a vector or string is
/// its u64 length, then its elements; items() are elements without a length
/// (both sides know it). Reading is strict: a stream that ends early, a
/// length or a constant that differs throws std::runtime_error, its message
/// "<context>: ..." naming the field.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <ostream>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace dtec::bin {

static_assert(std::endian::native == std::endian::little,
              "checkpoints are little-endian and written as the memory holds them");

/// What an archive stores as its memory image.
template <class T>
concept Trivial = std::is_trivially_copyable_v<T>;

/// How many entries a vector field may have when read: never more than
/// `max` (a corrupt length must not allocate gigabytes), exactly `max` if
/// `exact`.
struct Length {
  std::uint64_t max = 1ULL << 32;
  bool exact = false;
};
/// Exactly `n` entries.
inline Length exactly(long long n) { return {static_cast<std::uint64_t>(n), true}; }
/// At most `n` entries.
inline Length at_most(std::uint64_t n) { return {n, false}; }

/// Writes fields to a stream. `context` names the writer in messages and
/// must outlive it.
class ArchiveWriter {
public:
  /// visit_state's `if constexpr (A::kReading)` selects what only loading does.
  static constexpr bool kReading = false;

  ArchiveWriter(std::ostream& out, std::string_view context) : out_(out), context_(context) {}

  /// A value (a scalar, or a struct or array of them) as its memory image.
  template <Trivial T>
  void field(std::string_view /*name*/, const T& value) {
    put(&value, sizeof(T));
  }
  /// A vector: its length, then its elements (`length` is the reader's).
  template <Trivial T>
  void field(std::string_view name, const std::vector<T>& values, Length /*length*/ = {}) {
    field(name, static_cast<std::uint64_t>(values.size()));
    items(name, std::span<const T>(values));
  }
  /// A string: its length, then its characters.
  void field(std::string_view name, const std::string& text) {
    field(name, static_cast<std::uint64_t>(text.size()));
    put(text.data(), text.size());
  }
  /// Elements whose count both sides know: no length is written.
  template <class T, std::size_t E>
    requires Trivial<std::remove_const_t<T>>
  void items(std::string_view /*name*/, std::span<T, E> values) {
    put(values.data(), values.size_bytes());
  }
  /// A constant the reader checks (magic, version, a dimension): written as
  /// a field. `explain` is the reader's.
  template <Trivial T, class... Explain>
  void expect(std::string_view name, const T& value, Explain&&... /*explain*/) {
    field(name, value);
  }
  /// The stream itself, for a component that writes itself to one
  /// (policy::Policy::save).
  std::ostream& stream() { return out_; }

private:
  void put(const void* data, std::size_t bytes) {
    out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
    if (!out_) throw std::runtime_error(fmt::format("{}: write failed", context_));
  }

  std::ostream& out_;
  std::string_view context_;
};

/// Reads fields from a stream, strictly. `context` names the reader in
/// messages ("replay checkpoint: ...") and must outlive it.
class ArchiveReader {
public:
  /// visit_state's `if constexpr (A::kReading)` selects what only loading does.
  static constexpr bool kReading = true;

  ArchiveReader(std::istream& in, std::string_view context) : in_(in), context_(context) {}

  /// A value written by ArchiveWriter::field.
  template <Trivial T>
  void field(std::string_view name, T& value) {
    get(&value, sizeof(T), name);
  }
  /// A vector of at most (or exactly) `length` entries.
  template <Trivial T>
  void field(std::string_view name, std::vector<T>& values, Length length = {}) {
    std::uint64_t n = 0;
    field(name, n);
    if (n > length.max || (length.exact && n != length.max)) {
      fail(fmt::format("{} has {} entries, expected {}{}", name, n, length.exact ? "" : "at most ",
                       length.max));
    }
    // Read in chunks of at most 1 MiB, so that memory follows the bytes that
    // are really there.
    constexpr std::uint64_t kChunk = std::max<std::uint64_t>(1, (1u << 20) / sizeof(T));
    std::vector<T> v;
    while (v.size() < n) {
      const std::size_t at = v.size();
      const auto take = static_cast<std::size_t>(std::min<std::uint64_t>(kChunk, n - at));
      v.resize(at + take);
      get(v.data() + at, take * sizeof(T), name);
    }
    values = std::move(v);
  }
  /// A string of at most 2^30 characters.
  void field(std::string_view name, std::string& text) {
    std::vector<char> chars;
    field(name, chars, at_most(1ULL << 30));
    text.assign(chars.begin(), chars.end());
  }
  /// Elements whose count both sides know, into `values`.
  template <Trivial T, std::size_t E>
  void items(std::string_view name, std::span<T, E> values) {
    get(values.data(), values.size_bytes(), name);
  }
  /// A constant: throws "<name> is <read>, expected <value>" if the stream
  /// holds another.
  template <Trivial T>
    requires std::is_arithmetic_v<T>
  void expect(std::string_view name, const T& value) {
    expect(name, value, [&](const T& got) {
      return fmt::format("{} is {}, expected {}", name, got, value);
    });
  }
  /// A constant: throws with the message `explain(read)` if the stream holds
  /// another.
  template <Trivial T, class Explain>
  void expect(std::string_view name, const T& value, Explain&& explain) {
    T got{};
    field(name, got);
    if (!(got == value)) fail(explain(got));
  }
  /// Throws std::runtime_error "<context>: <message>" (a check of what was
  /// read that only the component can make).
  [[noreturn]] void fail(const std::string& message) const {
    throw std::runtime_error(fmt::format("{}: {}", context_, message));
  }
  /// The stream itself, for a component that reads itself from one
  /// (policy::Policy::load).
  std::istream& stream() { return in_; }

private:
  void get(void* data, std::size_t bytes, std::string_view name) {
    if (bytes == 0) return;
    in_.read(static_cast<char*>(data), static_cast<std::streamsize>(bytes));
    if (!in_ || static_cast<std::size_t>(in_.gcount()) != bytes) {
      fail(fmt::format("truncated inside {}", name));
    }
  }

  std::istream& in_;
  std::string_view context_;
};

/// Whether every value read is finite (a component's check on loading).
inline bool all_finite(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(), [](double x) { return std::isfinite(x); });
}

/// A component that lists its state in save_state(ArchiveWriter&) const and
/// load_state(ArchiveReader&) (an interface's implementations, whose
/// visit_state cannot be a template), visited like a field.
template <class A, class C>
void component(A& archive, C& c) {
  if constexpr (A::kReading) {
    c.load_state(archive);
  } else {
    c.save_state(archive);
  }
}

}  // namespace dtec::bin
