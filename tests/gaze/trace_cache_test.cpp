// Binary cache: round trip, and every kind of damage is an InputError that
// names the file.
#include <gtest/gtest.h>

#include <functional>

#include "dtec/gaze/attention_trace.hpp"
#include "dtec/gaze/trace_cache.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"
#include "gaze_test_util.hpp"

namespace dtec::gaze {
namespace {

using test::TempDir;

AttentionTrace sample_trace() {
  AttentionTrace t;
  t.users = 3;
  t.slots = 5;
  t.tiling.tile_rows = 3;
  t.tiling.tile_cols = 5;
  t.tiling.frames_per_gop = 12;
  t.tiling.fov_lon_deg = 110.25;
  t.tiling.fov_lat_deg = 0.1;
  t.tiling.manhattan = true;
  t.tiling.neighbourhood_radius = 2;
  for (int i = 0; i < 15; ++i) {
    const auto n3 = static_cast<std::uint16_t>(1 + i % 3);
    const auto n2 = static_cast<std::uint16_t>(i % 7);
    t.counts.push_back({static_cast<std::uint16_t>(15 - n2 - n3), n2, n3});
  }
  return t;
}

// Layout from docs/gaze.md, written out independently of the code under test.
constexpr std::size_t kHeader = 56;

std::uint64_t fnv1a64(const std::string& s, std::size_t n) {
  std::uint64_t h = 14695981039346656037ULL;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(s[i]);
    h *= 1099511628211ULL;
  }
  return h;
}

void reseal(std::string& bytes) {
  const std::uint64_t h = fnv1a64(bytes, bytes.size() - 8);
  for (int i = 0; i < 8; ++i)
    bytes[bytes.size() - 8 + i] = static_cast<char>((h >> (8 * i)) & 0xFF);
}

void put32(std::string& bytes, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<char>((v >> (8 * i)) & 0xFF);
}

TEST(TraceCache, RoundTrip) {
  TempDir dir;
  const AttentionTrace t = sample_trace();
  save_trace(dir / "t.bin", t);
  const AttentionTrace back = load_trace(dir / "t.bin");
  EXPECT_EQ(back.users, 3);
  EXPECT_EQ(back.slots, 5);
  EXPECT_EQ(back.tiling, t.tiling);
  EXPECT_EQ(back.counts, t.counts);
  EXPECT_EQ(std::filesystem::file_size(dir / "t.bin"), kHeader + 15 * 6 + 8);
}

TEST(TraceCache, RefusesInconsistentTrace) {
  TempDir dir;
  AttentionTrace t = sample_trace();
  t.counts.pop_back();
  EXPECT_THROW(save_trace(dir / "t.bin", t), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "t.bin"));
}

struct Damage {
  const char* label;
  std::function<void(std::string&)> apply;
  const char* says;
};

class TraceCacheDamaged : public ::testing::TestWithParam<Damage> {};

TEST_P(TraceCacheDamaged, IsAnInputErrorNamingTheFile) {
  TempDir dir;
  const auto path = dir / "t.bin";
  save_trace(path, sample_trace());
  std::string bytes = read_file(path);
  GetParam().apply(bytes);
  write_file_atomic(path, bytes);
  try {
    load_trace(path);
    FAIL() << "accepted: " << GetParam().label;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(GetParam().says), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TraceCacheDamaged,
    ::testing::Values(
        Damage{"FlippedPayloadByte", [](std::string& b) { b[kHeader + 7] ^= 0x10; }, "checksum"},
        Damage{"FlippedHeaderFov", [](std::string& b) { b[30] ^= 0x01; }, "checksum"},
        Damage{"FlippedChecksum", [](std::string& b) { b.back() ^= 0x01; }, "checksum"},
        Damage{"TruncatedByOne", [](std::string& b) { b.pop_back(); }, "truncated"},
        Damage{"TruncatedToHeader", [](std::string& b) { b.resize(kHeader + 8); }, "truncated"},
        Damage{"TruncatedToTenBytes", [](std::string& b) { b.resize(10); }, "truncated"},
        Damage{"Empty", [](std::string& b) { b.clear(); }, "truncated"},
        Damage{"ExtraByte", [](std::string& b) { b.push_back('x'); }, "oversized"},
        Damage{"WrongMagic", [](std::string& b) { b[0] = 'X'; }, "magic"},
        Damage{"OtherVersion", [](std::string& b) { put32(b, 8, 2); }, "version 2"},
        Damage{"AbsurdSizes",
               [](std::string& b) {
                 put32(b, 48, 0x7FFFFFFF);  // users
                 put32(b, 52, 0x7FFFFFFF);  // slots
               },
               "truncated"},
        Damage{"NegativeUsers", [](std::string& b) { put32(b, 48, 0xFFFFFFFF); }, "users"},
        Damage{"CountsDoNotSumToN",
               [](std::string& b) {
                 b[kHeader + 2 * 6] = 9;  // N_1 of entry 2, checksum made valid again
                 reseal(b);
               },
               "N_1 + N_2 + N_3"},
        Damage{"ZeroTileRows",
               [](std::string& b) {
                 put32(b, 12, 0);
                 reseal(b);
               },
               "tile_rows"}),
    [](const auto& info) { return std::string(info.param.label); });

TEST(TraceCache, MissingAndDirectory) {
  TempDir dir;
  try {
    load_trace(dir / "absent.bin");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.bin"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_trace(dir.path()), InputError);
}

}  // namespace
}  // namespace dtec::gaze
