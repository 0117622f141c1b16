#include "dtec/experiment/checkpoint.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>

#include "dtec/util/atomic_file.hpp"
#include "dtec/util/binary_io.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace {

constexpr char kMagic[8] = {'D', 'T', 'E', 'C', 'C', 'K', 'P', 'T'};
constexpr std::size_t kHeader = 8 + 4 + 8;

template <class T>
void append(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
T take(std::string_view data, std::size_t at) {
  T v{};
  std::memcpy(&v, data.data() + at, sizeof(T));
  return v;
}

}  // namespace

std::string encode_checkpoint(std::string_view payload) {
  std::string out(kMagic, sizeof(kMagic));
  append<std::uint32_t>(out, kCheckpointVersion);
  append<std::uint64_t>(out, payload.size());
  out.append(payload);
  append<std::uint64_t>(out, bin::fnv1a64(payload));
  return out;
}

std::string decode_checkpoint(std::string_view data, std::string_view file) {
  const std::string name(file);
  if (data.size() < kHeader + 8 || std::memcmp(data.data(), kMagic, sizeof(kMagic)) != 0) {
    throw InputError(name + ": not a dtec checkpoint (bad magic or shorter than its header)");
  }
  const auto version = take<std::uint32_t>(data, 8);
  if (version != kCheckpointVersion) {
    // Older formats are not read: a checkpoint lives as long as its run,
    // which is finished with the dtec that started it.
    throw InputError(fmt::format("{}: checkpoint format version {}, this dtec reads version {}{}",
                                 name, version, kCheckpointVersion,
                                 version < kCheckpointVersion
                                     ? " (an older dtec's, which still reads it)"
                                     : ""));
  }
  const auto size = take<std::uint64_t>(data, 12);
  if (size != data.size() - kHeader - 8) {
    throw InputError(fmt::format("{}: truncated or padded checkpoint ({} payload bytes, header "
                                 "says {})",
                                 name, data.size() - kHeader - 8, size));
  }
  const std::string_view payload = data.substr(kHeader, size);
  if (bin::fnv1a64(payload) != take<std::uint64_t>(data, kHeader + size)) {
    throw InputError(name + ": checkpoint checksum mismatch (the file is corrupt)");
  }
  return std::string(payload);
}

void write_checkpoint(const std::filesystem::path& path, std::string_view payload) {
  write_file_atomic(path, encode_checkpoint(payload));
}

std::string read_checkpoint(const std::filesystem::path& path) {
  return decode_checkpoint(read_file(path), path.string());
}

}  // namespace dtec::experiment
