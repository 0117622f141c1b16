// The synthetic generator: determinism, format, behaviour, and the
// distribution of N_{k,a} it produces (docs/gaze.md quotes these numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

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

using test::TempDir;

GazeConfig short_videos() {
  GazeConfig c;
  c.synthetic_video_duration_s = {2, 4};
  return c;
}

bool same(const std::vector<GazeSample>& a, const std::vector<GazeSample>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].frame != b[i].frame || a[i].head_x != b[i].head_x || a[i].head_y != b[i].head_y ||
        a[i].gaze_x != b[i].gaze_x || a[i].gaze_y != b[i].gaze_y) {
      return false;
    }
  }
  return true;
}

double wrapped_deg(double dx) {
  double d = dx * 360.0;
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

TEST(Synthetic, DeterministicInSeedViewerAndVideo) {
  const GazeConfig c;
  const auto a = synthesize_video(c, 7, 3, 5);
  EXPECT_TRUE(same(a, synthesize_video(c, 7, 3, 5)));
  EXPECT_FALSE(same(a, synthesize_video(c, 8, 3, 5)));
  EXPECT_FALSE(same(a, synthesize_video(c, 7, 4, 5)));
  EXPECT_FALSE(same(a, synthesize_video(c, 7, 3, 6)));
}

TEST(Synthetic, LengthFramesAndRanges) {
  GazeConfig c;
  c.synthetic_frame_rate_hz = 25;
  c.synthetic_video_duration_s = {10, 12};
  for (int v = 1; v <= 20; ++v) {
    const auto s = synthesize_video(c, 1, 1 + v % 3, v);
    ASSERT_GE(s.size(), 250u);
    ASSERT_LE(s.size(), 300u);
    for (std::size_t i = 0; i < s.size(); ++i) {
      ASSERT_EQ(s[i].frame, static_cast<std::int64_t>(i));
      for (const double x : {s[i].head_x, s[i].head_y, s[i].gaze_x, s[i].gaze_y}) {
        ASSERT_TRUE(x >= 0.0 && x <= 1.0) << x;
      }
      // Eye-in-head offsets stay within the eye's range (45°, 35°), plus one
      // frame of head motion before the eye re-centres, plus jitter.
      ASSERT_LE(std::abs(wrapped_deg(s[i].gaze_x - s[i].head_x)), 55.0);
      ASSERT_LE(std::abs((s[i].gaze_y - s[i].head_y) * 180.0), 40.0);
    }
    // Xu et al.: every video starts at longitude 180°, latitude 0°.
    EXPECT_EQ(s[0].head_x, 0.5);
    EXPECT_EQ(s[0].head_y, 0.5);
  }
}

TEST(Synthetic, HeadMovesSlowlyAndStaysNearTheEquator) {
  const GazeConfig c;
  double lat_abs = 0;
  double max_step = 0;
  double lon_travel = 0;
  std::size_t n = 0;
  for (int v = 1; v <= 10; ++v) {
    const auto s = synthesize_video(c, 3, 2, v);
    for (std::size_t i = 0; i < s.size(); ++i) {
      lat_abs += std::abs((s[i].head_y - 0.5) * 180.0);
      ++n;
      if (i > 0) {
        const double step = std::abs(wrapped_deg(s[i].head_x - s[i - 1].head_x));
        max_step = std::max(max_step, step);
        lon_travel += step;
      }
    }
  }
  EXPECT_LT(lat_abs / static_cast<double>(n), 20.0);
  EXPECT_LT(max_step, 10.0);    // < 300°/s even in a fast head turn
  EXPECT_GT(lon_travel, 90.0);  // but the head does look around
}

TEST(Synthetic, HasFixationsSaccadesAndPursuit) {
  // Classify frame-to-frame gaze motion in the world (degrees per frame at
  // 30 Hz; a fixation is world-stable while the head moves): fixations
  // barely move (jitter), saccades jump > 5°, pursuit moves 5–30°/s =
  // 0.17–1°/frame.
  const GazeConfig c;
  std::size_t still = 0, jump = 0, total = 0;
  for (int v = 1; v <= 20; ++v) {
    const auto s = synthesize_video(c, 11, 1, v);
    for (std::size_t i = 1; i < s.size(); ++i) {
      const double dx = wrapped_deg(s[i].gaze_x - s[i - 1].gaze_x);
      const double dy = (s[i].gaze_y - s[i - 1].gaze_y) * 180;
      const double d = std::hypot(dx, dy);
      still += d < 1.5;
      jump += d > 5.0;
      ++total;
    }
  }
  const double f_still = static_cast<double>(still) / static_cast<double>(total);
  const double f_jump = static_cast<double>(jump) / static_cast<double>(total);
  std::printf("[ gaze     ] frames: %.1f%% still, %.1f%% saccadic jumps\n", 100 * f_still,
              100 * f_jump);
  EXPECT_GT(f_still, 0.7);
  EXPECT_GT(f_jump, 0.01);  // about 1–3 saccades a second, some of them small
  EXPECT_LT(f_jump, 0.15);
}

TEST(Synthetic, WrittenDataSetEqualsInMemory) {
  TempDir dir;
  const GazeConfig c = short_videos();
  write_synthetic_dataset(dir.path(), c, 2, 3, 99);
  const auto files = list_dataset(dir.path());
  ASSERT_EQ(files.size(), 6u);
  EXPECT_EQ(files[0].path, dir / "Gaze_txt_files/p001/v001.txt");
  EXPECT_EQ(files[5].path, dir / "Gaze_txt_files/p002/v003.txt");
  for (int p = 1; p <= 2; ++p) {
    for (int v = 1; v <= 3; ++v) {
      const auto& f = files[static_cast<std::size_t>((p - 1) * 3 + v - 1)];
      EXPECT_TRUE(same(read_gaze_file(f.path), synthesize_video(c, 99, p, v))) << f.path;
    }
  }
}

TEST(Synthetic, NamesWidenWithTheCount) {
  TempDir dir;
  GazeConfig c = short_videos();
  c.synthetic_video_duration_s = {0.2, 0.2};
  write_synthetic_dataset(dir.path(), c, 1, 1000, 1);
  EXPECT_TRUE(std::filesystem::exists(dir / "Gaze_txt_files/p001/v0001.txt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "Gaze_txt_files/p001/v1000.txt"));
  const auto files = list_dataset(dir.path());
  ASSERT_EQ(files.size(), 1000u);
  EXPECT_EQ(files[99].video, "v0100");  // name order is index order
}

TEST(Synthetic, BadArgumentsAreInputErrors) {
  TempDir dir;
  GazeConfig c;
  EXPECT_THROW(synthesize_video(c, 1, 0, 1), InputError);
  EXPECT_THROW(write_synthetic_dataset(dir.path(), c, 0, 1, 1), InputError);
  c.synthetic_frame_rate_hz = 0;
  EXPECT_THROW(synthesize_video(c, 1, 1, 1), InputError);
  c = {};
  c.synthetic_video_duration_s = {5, 4};
  EXPECT_THROW(synthesize_video(c, 1, 1, 1), InputError);
}

struct Stats {
  double mean[3] = {0, 0, 0};
  std::map<TileCounts, int> freq;
  int gops = 0;
};

Stats stats_of(const AttentionTrace& t) {
  Stats s;
  for (const auto& c : t.counts) {
    for (int a = 0; a < 3; ++a) s.mean[a] += c[static_cast<std::size_t>(a)];
    ++s.freq[c];
  }
  s.gops = static_cast<int>(t.counts.size());
  for (double& m : s.mean) m /= s.gops;
  return s;
}

void print(const char* label, const Stats& s) {
  std::printf("[ gaze     ] %s over %d GoPs: mean (N1, N2, N3) = (%.2f, %.2f, %.2f); top:", label,
              s.gops, s.mean[0], s.mean[1], s.mean[2]);
  std::vector<std::pair<int, TileCounts>> top;
  for (const auto& [c, n] : s.freq) top.push_back({n, c});
  std::sort(top.rbegin(), top.rend());
  for (std::size_t i = 0; i < std::min<std::size_t>(8, top.size()); ++i) {
    std::printf(" (%d,%d,%d) %.1f%%", top[i].second[0], top[i].second[1], top[i].second[2],
                100.0 * top[i].first / s.gops);
  }
  int in_range = 0;
  for (const auto& [c, n] : s.freq) {
    if (c[2] >= 1 && c[2] <= 3 && c[1] >= 4 && c[1] <= 13) in_range += n;
  }
  std::printf("; 1<=N3<=3 and 4<=N2<=13 in %.1f%%\n", 100.0 * in_range / s.gops);
}

// The default tiling must give Table III-like distributions (docs/gaze.md):
// 1–3 tiles at level 3, roughly 4–13 at level 2. 4 users × 5000 slots =
// 20000 GoPs of the default configuration.
TEST(SyntheticDistribution, DefaultChebyshevMatchesTableIII) {
  const Config c = default_config();
  const Stats s = stats_of(build_synthetic_trace(c, 4, 5000, 2018, 1));
  print("chebyshev r=1", s);
  EXPECT_GE(s.mean[2], 1.0);
  EXPECT_LE(s.mean[2], 3.0);
  EXPECT_GE(s.mean[1], 4.0);
  EXPECT_LE(s.mean[1], 13.0);
}

TEST(SyntheticDistribution, ManhattanForComparison) {
  Config c = default_config();
  c.gaze.neighbourhood = Neighbourhood::kManhattan;
  const Stats s = stats_of(build_synthetic_trace(c, 4, 5000, 2018, 1));
  print("manhattan r=1", s);
  EXPECT_GE(s.mean[2], 1.0);  // the level-3 tiles do not depend on the metric
  EXPECT_LT(s.mean[1], 8.0);  // a plus shape has at most 4 neighbours per gaze tile
}

TEST(SyntheticDistribution, RadiusTwoForComparison) {
  // docs/gaze.md quotes these; radius 2 overshoots Table III's level-2 range
  // under Chebyshev (most GoPs have 13–15 tiles at level 2).
  for (const Neighbourhood metric : {Neighbourhood::kChebyshev, Neighbourhood::kManhattan}) {
    Config c = default_config();
    c.gaze.neighbourhood = metric;
    c.gaze.neighbourhood_radius = 2;
    const Stats s = stats_of(build_synthetic_trace(c, 4, 5000, 2018, 1));
    print(metric == Neighbourhood::kChebyshev ? "chebyshev r=2" : "manhattan r=2", s);
    EXPECT_GT(s.mean[1], 8.0);
  }
}

TEST(SyntheticDistribution, VideosDiffer) {
  // Per-video behaviour makes per-video attention statistics differ: the
  // mean N_3 of the busiest video is well above that of the calmest.
  const TilingParams p;
  GazeConfig c;
  c.synthetic_video_duration_s = {60, 60};
  double lo = 1e9, hi = 0;
  for (int v = 1; v <= 12; ++v) {
    const auto s = synthesize_video(c, 2018, 1, v);
    double sum = 0;
    int gops = 0;
    for (std::size_t i = 0; i + 16 <= s.size(); i += 16, ++gops) {
      sum += gop_tile_counts(std::span(s).subspan(i, 16), p)[2];
    }
    lo = std::min(lo, sum / gops);
    hi = std::max(hi, sum / gops);
  }
  std::printf("[ gaze     ] per-video mean N3 over 12 videos: %.2f .. %.2f\n", lo, hi);
  EXPECT_GT(hi - lo, 0.3);
}

}  // namespace
}  // namespace dtec::gaze
