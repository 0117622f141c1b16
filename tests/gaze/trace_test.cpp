// Long-trace assembly: hand-checked concatenation, the in-memory synthetic
// path against the write + list + build path, determinism.
#include <gtest/gtest.h>

#include "dtec/config/config.hpp"
#include "dtec/gaze/attention_trace.hpp"
#include "dtec/gaze/gaze_file_ref.hpp"
#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/gaze/synthetic.hpp"
#include "dtec/gaze/tile_counter.hpp"
#include "dtec/gaze/tiling_params.hpp"
#include "dtec/gaze/trace_assembly.hpp"
#include "dtec/util/error.hpp"
#include "gaze_test_util.hpp"

namespace dtec::gaze {
namespace {

using test::in_tile;
using test::TempDir;

TileCounts tc(int n1, int n2, int n3) {
  return {static_cast<std::uint16_t>(n1), static_cast<std::uint16_t>(n2),
          static_cast<std::uint16_t>(n3)};
}

Config small_pool() {
  Config c = default_config();
  c.gaze.synthetic_viewers = 3;
  c.gaze.synthetic_videos = 4;
  c.gaze.synthetic_video_duration_s = {2, 4};  // 60–120 frames: GoPs straddle files
  return c;
}

TEST(BuildTrace, ConcatenatesFilesAndCutsGops) {
  // One file of 20 frames: 16 in tile (1,1), then 4 in tile (1,2). With one
  // file every draw picks it, so each user's stream is the file repeated:
  // GoP 0 = frames 0–15 → {(1,1)}; GoP 1 = 16–19 + 0–11 → {(1,2), (1,1)};
  // GoP 2 = 12–15 + 16–19 + 0–7 → {(1,1), (1,2)}.
  TempDir dir;
  std::vector<GazeSample> s(16, in_tile(1, 1));
  s.insert(s.end(), 4, in_tile(1, 2));
  for (std::size_t i = 0; i < s.size(); ++i) s[i].frame = static_cast<std::int64_t>(i);
  std::filesystem::create_directories(dir / "p001");
  write_gaze_file(dir / "p001/only.txt", s);
  const auto files = list_dataset(dir.path());
  const AttentionTrace t = build_trace(files, TilingParams{}, 2, 3, 5);
  EXPECT_EQ(t.users, 2);
  EXPECT_EQ(t.slots, 3);
  EXPECT_EQ(t.tiling, TilingParams{});
  ASSERT_EQ(t.counts.size(), 6u);
  for (int u = 0; u < 2; ++u) {
    EXPECT_EQ(t.at(0, u), tc(7, 8, 1));
    EXPECT_EQ(t.at(1, u), tc(4, 10, 2));
    EXPECT_EQ(t.at(2, u), tc(4, 10, 2));
  }
}

TEST(BuildTrace, SyntheticInMemoryEqualsWrittenDataSet) {
  const Config c = small_pool();
  TempDir dir;
  write_synthetic_dataset(dir.path(), c.gaze, 3, 4, 2018);
  const auto files = list_dataset(dir.path());
  ASSERT_EQ(files.size(), 12u);
  const AttentionTrace from_files = build_trace(files, tiling_params(c), 3, 400, 77);
  const AttentionTrace in_memory = build_synthetic_trace(c, 3, 400, 2018, 77);
  EXPECT_EQ(in_memory.users, from_files.users);
  EXPECT_EQ(in_memory.slots, from_files.slots);
  EXPECT_EQ(in_memory.tiling, from_files.tiling);
  EXPECT_EQ(in_memory.counts, from_files.counts);
  // And with another tiling (Manhattan, radius 2, F = 7).
  Config m = c;
  m.gaze.neighbourhood = Neighbourhood::kManhattan;
  m.gaze.neighbourhood_radius = 2;
  m.system.frames_per_gop = 7;
  EXPECT_EQ(build_synthetic_trace(m, 2, 300, 2018, 3).counts,
            build_trace(files, tiling_params(m), 2, 300, 3).counts);
}

TEST(BuildTrace, RecordsTheSamplesEachGopWasTiledFrom) {
  // The hand-checked file above: GoP 1 is frames 16–19 then 0–11.
  TempDir one;
  std::vector<GazeSample> s(16, in_tile(1, 1));
  s.insert(s.end(), 4, in_tile(1, 2));
  for (std::size_t i = 0; i < s.size(); ++i) s[i].frame = static_cast<std::int64_t>(i);
  std::filesystem::create_directories(one / "p001");
  write_gaze_file(one / "p001/only.txt", s);
  GazeTrace g;
  build_trace(list_dataset(one.path()), TilingParams{}, 2, 3, 5, &g);
  ASSERT_EQ(g.samples.size(), 2u * 3u * 16u);
  for (int f = 0; f < 16; ++f) EXPECT_EQ(g.at(1, 1)[f].frame, (16 + f) % 20) << f;
  // Many files, GoPs straddling them: recording changes no count, every
  // GoP's samples count to its N_{k,a}, and the written data set holds the
  // in-memory samples bit for bit.
  const Config c = small_pool();
  TempDir dir;
  write_synthetic_dataset(dir.path(), c.gaze, 3, 4, 2018);
  const auto files = list_dataset(dir.path());
  GazeTrace from_files, in_memory;
  const AttentionTrace t = build_trace(files, tiling_params(c), 3, 400, 77, &from_files);
  EXPECT_EQ(t.counts, build_trace(files, tiling_params(c), 3, 400, 77).counts);
  EXPECT_EQ(build_synthetic_trace(c, 3, 400, 2018, 77, &in_memory).counts, t.counts);
  TileCounter counter(tiling_params(c));
  for (int slot = 0; slot < t.slots; ++slot) {
    for (int u = 0; u < t.users; ++u) {
      EXPECT_EQ(gop_tile_counts(from_files.at(slot, u), counter), t.at(slot, u));
      const auto a = from_files.at(slot, u), b = in_memory.at(slot, u);
      for (std::size_t f = 0; f < a.size(); ++f) {
        EXPECT_TRUE(a[f].head_x == b[f].head_x && a[f].head_y == b[f].head_y &&
                    a[f].gaze_x == b[f].gaze_x && a[f].gaze_y == b[f].gaze_y);
      }
    }
  }
}

TEST(BuildTrace, DeterministicForASeedAndDifferentAcrossSeeds) {
  const Config c = small_pool();
  const auto a = build_synthetic_trace(c, 4, 300, 1, 1);
  EXPECT_EQ(a.counts, build_synthetic_trace(c, 4, 300, 1, 1).counts);
  EXPECT_NE(a.counts, build_synthetic_trace(c, 4, 300, 1, 2).counts);  // other files drawn
  EXPECT_NE(a.counts, build_synthetic_trace(c, 4, 300, 2, 1).counts);  // other data set
  // Users draw different files from one stream.
  int same = 0;
  for (int t = 0; t < 300; ++t) same += a.at(t, 0) == a.at(t, 1);
  EXPECT_LT(same, 250);
}

TEST(BuildTrace, CountsSumToN) {
  Config c = small_pool();
  c.system.tile_rows = 3;
  c.system.tile_cols = 5;
  const auto t = build_synthetic_trace(c, 3, 500, 9, 9);
  for (const auto& n : t.counts) {
    ASSERT_EQ(n[0] + n[1] + n[2], 15);
    ASSERT_GE(n[2], 1);
  }
}

TEST(BuildTrace, BadArgumentsAndFiles) {
  const Config c = small_pool();
  EXPECT_THROW(build_synthetic_trace(c, 0, 10, 1, 1), InputError);
  EXPECT_THROW(build_synthetic_trace(c, 1, 0, 1, 1), InputError);
  EXPECT_THROW(build_trace({}, TilingParams{}, 1, 1, 1), InputError);
  // A malformed file surfaces with its name and line when it is drawn.
  TempDir dir;
  test::write_text(dir / "p001/bad.txt", "0,0,0,0.5,0.5,0,0.5,0.5\n0,1,0,0.5,2,0,0.5,0.5\n");
  const auto files = list_dataset(dir.path());
  try {
    build_trace(files, TilingParams{}, 1, 5, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:2:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dtec::gaze
