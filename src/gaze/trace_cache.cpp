// Binary cache of an AttentionTrace (layout: docs/gaze.md). Little-endian
// on every host, fields written one by one (no struct dumps), so a cache is
// portable and its layout is exactly what the doc says.
#include <bit>
#include <cstring>
#include <string>

#include "dtec/gaze/tiling_params.hpp"
#include "dtec/gaze/trace_cache.hpp"
#include "dtec/util/binary_io.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::gaze {
namespace {

constexpr char kMagic[8] = {'D', 'T', 'E', 'C', 'G', 'A', 'Z', 'E'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 56;
constexpr std::size_t kChecksumBytes = 8;
constexpr std::size_t kBytesPerCount = 2;

// FNV-1a 64 (bin::fnv1a64): enough to catch a flipped byte or a torn copy;
// the cache is not a security boundary.
using bin::fnv1a64;

void put_u(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
}

std::uint64_t get_u(std::string_view in, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) {
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(in[at + i])) << (8 * i);
  }
  return v;
}

std::int32_t get_i32(std::string_view in, std::size_t at) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(get_u(in, at, 4)));
}

}  // namespace

void save_trace(const std::filesystem::path& path, const AttentionTrace& trace) {
  validate_tiling(trace.tiling);
  if (trace.users < 1 || trace.slots < 1 ||
      trace.counts.size() != static_cast<std::size_t>(trace.users) * trace.slots) {
    throw InputError(path.string() + ": refusing to save an inconsistent trace (" +
                     std::to_string(trace.users) + " users x " + std::to_string(trace.slots) +
                     " slots, " + std::to_string(trace.counts.size()) + " counts)");
  }
  const TilingParams& p = trace.tiling;
  std::string out;
  out.reserve(kHeaderBytes + trace.counts.size() * 3 * kBytesPerCount + kChecksumBytes);
  out.append(kMagic, sizeof kMagic);
  put_u(out, kVersion, 4);
  put_u(out, static_cast<std::uint32_t>(p.tile_rows), 4);
  put_u(out, static_cast<std::uint32_t>(p.tile_cols), 4);
  put_u(out, static_cast<std::uint32_t>(p.frames_per_gop), 4);
  put_u(out, std::bit_cast<std::uint64_t>(p.fov_lon_deg), 8);
  put_u(out, std::bit_cast<std::uint64_t>(p.fov_lat_deg), 8);
  put_u(out, p.manhattan ? 1 : 0, 4);
  put_u(out, static_cast<std::uint32_t>(p.neighbourhood_radius), 4);
  put_u(out, static_cast<std::uint32_t>(trace.users), 4);
  put_u(out, static_cast<std::uint32_t>(trace.slots), 4);
  for (const TileCounts& c : trace.counts) {
    for (const std::uint16_t n : c) put_u(out, n, 2);
  }
  put_u(out, fnv1a64(out), 8);
  write_file_atomic(path, out);
}

AttentionTrace load_trace(const std::filesystem::path& path) {
  return parse_trace(read_file(path), path.string());
}

AttentionTrace parse_trace(std::string_view data, std::string_view file) {
  const std::string name(file);
  auto bad = [&](const std::string& what) { throw InputError(name + ": " + what); };
  if (data.size() < kHeaderBytes + kChecksumBytes) {
    bad("truncated gaze cache (" + std::to_string(data.size()) + " bytes, the header alone is " +
        std::to_string(kHeaderBytes + kChecksumBytes) + ")");
  }
  if (std::memcmp(data.data(), kMagic, sizeof kMagic) != 0) {
    bad("not a dtec gaze cache (bad magic bytes; expected a file written by `dtec gaze build`)");
  }
  const auto version = static_cast<std::uint32_t>(get_u(data, 8, 4));
  if (version != kVersion) {
    bad("gaze cache format version " + std::to_string(version) + ", this build reads version " +
        std::to_string(kVersion) + " (rebuild it with `dtec gaze build`)");
  }
  AttentionTrace t;
  TilingParams& p = t.tiling;
  p.tile_rows = get_i32(data, 12);
  p.tile_cols = get_i32(data, 16);
  p.frames_per_gop = get_i32(data, 20);
  p.fov_lon_deg = std::bit_cast<double>(get_u(data, 24, 8));
  p.fov_lat_deg = std::bit_cast<double>(get_u(data, 32, 8));
  const auto manhattan = static_cast<std::uint32_t>(get_u(data, 40, 4));
  p.neighbourhood_radius = get_i32(data, 44);
  t.users = get_i32(data, 48);
  t.slots = get_i32(data, 52);
  // Sizes are checked against the file length before anything is
  // allocated, so a corrupt header cannot ask for terabytes.
  if (t.users < 1 || t.slots < 1) {
    bad("corrupt gaze cache: " + std::to_string(t.users) + " users x " + std::to_string(t.slots) +
        " slots");
  }
  const std::size_t entries = static_cast<std::size_t>(t.users) * static_cast<std::size_t>(t.slots);
  const std::size_t room = (data.size() - kHeaderBytes - kChecksumBytes) / (3 * kBytesPerCount);
  // Compared before multiplying: users·slots·6 can overflow 64 bits.
  const std::size_t expected =
      entries > room ? 0 : kHeaderBytes + entries * 3 * kBytesPerCount + kChecksumBytes;
  if (entries > room || data.size() != expected) {
    bad(std::string(entries > room ? "truncated" : "oversized") +
        " gaze cache: " + std::to_string(data.size()) + " bytes, too " +
        (entries > room ? "few" : "many") + " for the header's " + std::to_string(t.users) +
        " users x " + std::to_string(t.slots) + " slots");
  }
  const std::size_t body = data.size() - kChecksumBytes;
  if (fnv1a64(data.substr(0, body)) != get_u(data, body, 8)) {
    bad("gaze cache checksum mismatch (the file is corrupt; rebuild it with `dtec gaze build`)");
  }
  if (manhattan > 1) bad("corrupt gaze cache: neighbourhood flag " + std::to_string(manhattan));
  p.manhattan = manhattan == 1;
  try {
    validate_tiling(p);
  } catch (const InputError& e) {
    bad(std::string("corrupt gaze cache: ") + e.what());
  }
  const auto n = static_cast<std::uint32_t>(p.tile_rows * p.tile_cols);
  t.counts.resize(entries);
  std::size_t at = kHeaderBytes;
  for (std::size_t i = 0; i < entries; ++i) {
    std::uint32_t sum = 0;
    for (std::uint16_t& c : t.counts[i]) {
      c = static_cast<std::uint16_t>(get_u(data, at, 2));
      sum += c;
      at += 2;
    }
    if (sum != n) {
      bad("corrupt gaze cache: slot " + std::to_string(i / t.users) + ", user " +
          std::to_string(i % t.users) + ": N_1 + N_2 + N_3 = " + std::to_string(sum) +
          ", expected N = " + std::to_string(n));
    }
  }
  return t;
}

}  // namespace dtec::gaze
