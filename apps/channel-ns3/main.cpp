// dtec-channel-ns3: writes a channel trace (world::ChannelTrace) from
// ns-3's 3GPP TR 38.901 indoor channel. `dtec channel generate` runs it
// with its arguments. One ns-3 simulation per user (ns3_link.cpp), users
// shared among worker processes; a user's draws depend only on the seed and
// the user, so the bytes do not depend on the number of workers.
// docs/channel-traces.md.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/util/error.hpp"
#include "dtec/world/channel_trace.hpp"
#include "ns3_link.hpp"

namespace dtec::ns3gen {
namespace {

struct Args {
  std::string scenario;
  int users = 0;  // 0: system.users
  int slots = 0;
  std::string seed;
  std::string out;
  std::string config;
  std::vector<std::string> sets;
  double frequency_hz = 0;  // 0: world.carrier_frequency_hz
  double bandwidth_hz = 0;  // 0: the cell's band, SystemConfig::bandwidth_budget_hz()
  double speed_mps = -1;    // < 0: world.user_speed_mps
  double motion_half_width_m = 0.5;
  double direction_change_s = 1.0;
  double bs_height_m = 3.0;
  double ue_height_m = 1.5;
  int sub_slots = 3;
  int sub_bands = 4;
  int update_slots = 10;
  int workers = 2;
};

std::uint64_t parse_seed(const std::string& text) {
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || p != text.data() + text.size()) {
    throw InputError("--seed: expected a non-negative integer, got \"" + text + "\"");
  }
  return v;
}

/// Every point of the user's motion square lies 1–150 m (3D) from the AP,
/// the range of the 3GPP indoor models.
void check_distance(int user, const LinkSpec& s) {
  const double dx = std::abs(s.ue_m[0] - s.bs_m[0]), dy = std::abs(s.ue_m[1] - s.bs_m[1]);
  const double w = s.motion_half_width_m, dz = s.ue_m[2] - s.bs_m[2];
  const double near = std::hypot(std::max(dx - w, 0.0), std::max(dy - w, 0.0), dz);
  const double far = std::hypot(dx + w, dy + w, dz);
  if (near < 1.0 || far > 150.0) {
    throw InputError(fmt::format(
        "user {} at ({}, {}) m moves {:.2f}–{:.2f} m (3D) from the AP at ({}, {}, {}) m; the "
        "3GPP indoor models hold for 1–150 m", user, s.ue_m[0], s.ue_m[1], near, far,
        s.bs_m[0], s.bs_m[1], s.bs_m[2]));
  }
}

void write_all(int fd, const void* data, std::size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::write(fd, p, bytes);
    if (n <= 0) std::_Exit(3);
    p += n;
    bytes -= static_cast<std::size_t>(n);
  }
}

bool read_all(int fd, void* data, std::size_t bytes) {
  char* p = static_cast<char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::read(fd, p, bytes);
    if (n <= 0) return false;
    p += n;
    bytes -= static_cast<std::size_t>(n);
  }
  return true;
}

/// Simulates every user, `workers` processes sharing them (user k in worker
/// k mod workers).
std::vector<LinkTrace> simulate(const std::vector<LinkSpec>& specs, int workers) {
  const int users = static_cast<int>(specs.size());
  std::vector<LinkTrace> out(specs.size());
  workers = std::clamp(workers, 1, users);
  if (workers == 1) {
    for (int k = 0; k < users; ++k) out[k] = simulate_link(specs[k]);
    return out;
  }
  std::fflush(nullptr);
  std::vector<int> fds;
  std::vector<pid_t> pids;
  for (int w = 0; w < workers; ++w) {
    int fd[2];
    if (::pipe(fd) != 0) throw std::runtime_error("pipe failed");
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {  // the worker: simulate, then send everything
      ::close(fd[0]);
      std::vector<LinkTrace> mine;
      for (int k = w; k < users; k += workers) mine.push_back(simulate_link(specs[k]));
      for (const LinkTrace& t : mine) {
        write_all(fd[1], t.large_scale_db.data(), t.large_scale_db.size() * sizeof(double));
        write_all(fd[1], t.small_scale.data(), t.small_scale.size() * sizeof(double));
        write_all(fd[1], &t.los_slots, sizeof t.los_slots);
      }
      ::close(fd[1]);
      std::_Exit(0);
    }
    ::close(fd[1]);
    fds.push_back(fd[0]);
    pids.push_back(pid);
  }
  bool ok = true;
  for (int w = 0; w < workers; ++w) {
    for (int k = w; k < users; k += workers) {
      const LinkSpec& s = specs[k];
      LinkTrace& t = out[k];
      t.large_scale_db.resize(static_cast<std::size_t>(s.slots));
      t.small_scale.resize(static_cast<std::size_t>(s.slots) * s.sub_slots * s.sub_bands);
      ok = ok && read_all(fds[w], t.large_scale_db.data(), t.large_scale_db.size() * sizeof(double)) &&
           read_all(fds[w], t.small_scale.data(), t.small_scale.size() * sizeof(double)) &&
           read_all(fds[w], &t.los_slots, sizeof t.los_slots);
    }
    ::close(fds[w]);
  }
  for (const pid_t pid : pids) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    ok = ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  if (!ok) throw std::runtime_error("a worker process failed");
  return out;
}

/// Each user's gains over their long-run mean (docs/channel-traces.md).
world::ChannelTrace assemble(const std::vector<LinkSpec>& specs,
                             const std::vector<LinkTrace>& links, std::uint64_t seed) {
  const LinkSpec& s0 = specs.front();
  world::ChannelTrace t;
  t.scenario = s0.scenario;
  t.carrier_frequency_hz = s0.frequency_hz;
  t.bandwidth_hz = s0.bandwidth_hz;
  t.users = static_cast<int>(specs.size());
  t.slots = s0.slots;
  t.slot_s = s0.slot_s;
  t.window_s = s0.window_s;
  t.seed = seed;
  t.ns3_version = ns3_version();
  t.sub_slots = s0.sub_slots;
  t.sub_bands = s0.sub_bands;
  const int per = t.values_per_entry(), subs = per - 1;
  t.values.resize(static_cast<std::size_t>(t.users) * t.slots * per);
  constexpr double kFloor = std::numeric_limits<float>::min();
  for (int k = 0; k < t.users; ++k) {
    const LinkTrace& l = links[k];
    std::vector<double> large(l.large_scale_db.size());
    double mean_large = 0, mean_small = 0;
    for (std::size_t n = 0; n < large.size(); ++n) {
      large[n] = std::pow(10.0, l.large_scale_db[n] / 10.0);
      mean_large += large[n];
    }
    for (const double g : l.small_scale) mean_small += g;
    mean_large /= static_cast<double>(large.size());
    mean_small /= static_cast<double>(l.small_scale.size());
    t.mean_large_scale_db.push_back(10.0 * std::log10(mean_large));
    t.mean_small_scale.push_back(mean_small);
    for (int n = 0; n < t.slots; ++n) {
      float* v = t.values.data() + t.offset(n, k);
      v[0] = static_cast<float>(std::max(large[n] / mean_large, kFloor));
      for (int i = 0; i < subs; ++i) {
        const double g = l.small_scale[static_cast<std::size_t>(n) * subs + i] / mean_small;
        v[1 + i] = static_cast<float>(std::max(g, kFloor));
      }
    }
  }
  return t;
}

int run(const Args& a) {
  const auto start = std::chrono::steady_clock::now();
  Config config = a.config.empty() ? default_config() : load_config(a.config);
  if (a.users > 0) config.system.users = a.users;
  config = apply_overrides(config, a.sets);
  validate(config);
  const std::uint64_t seed = parse_seed(a.seed);
  const auto positions = placed_user_positions_m(config.system);
  std::vector<LinkSpec> specs;
  for (int k = 0; k < config.system.users; ++k) {
    LinkSpec s;
    s.scenario = a.scenario;
    s.frequency_hz = a.frequency_hz > 0 ? a.frequency_hz : config.world.carrier_frequency_hz;
    // The band the cell splits among its users (B_max, times K / reference
    // under resource_scaling = per_user): the sub-bands then span what the
    // replayed users share, as the trace world's nominal SNR assumes.
    s.bandwidth_hz = a.bandwidth_hz > 0 ? a.bandwidth_hz : config.system.bandwidth_budget_hz();
    s.slots = a.slots;
    s.slot_s = config.system.slot_duration_s();
    s.window_s = config.system.deadline_s;
    s.sub_slots = a.sub_slots;
    s.sub_bands = a.sub_bands;
    s.bs_m[0] = config.system.bs_position_m[0];
    s.bs_m[1] = config.system.bs_position_m[1];
    s.bs_m[2] = a.bs_height_m;
    s.ue_m[0] = positions[k][0];
    s.ue_m[1] = positions[k][1];
    s.ue_m[2] = a.ue_height_m;
    s.motion_half_width_m = a.motion_half_width_m;
    s.speed_mps = a.speed_mps >= 0 ? a.speed_mps : config.world.user_speed_mps;
    s.direction_change_s = a.direction_change_s;
    s.update_slots = a.update_slots;
    // MRG32k3a seeds lie in [1, 2^32 − 209); one run (substream) per user.
    s.ns3_seed = static_cast<std::uint32_t>(1 + seed % 4294967086ULL);
    s.ns3_run = static_cast<std::uint64_t>(k) + 1;
    check_distance(k, s);
    specs.push_back(s);
  }
  if (!(specs.front().window_s < specs.front().slot_s) ||
      !(a.update_slots * specs.front().slot_s - 1e-3 > specs.front().window_s)) {
    throw InputError("the delivery window (system.deadline_s) must be shorter than a slot");
  }
  const std::vector<LinkTrace> links = simulate(specs, a.workers);
  const world::ChannelTrace trace = assemble(specs, links, seed);
  const std::filesystem::path out(a.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  world::save_channel_trace(out, trace);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string los;
  for (const LinkTrace& l : links) {
    los += fmt::format("{}{:.0f}%", los.empty() ? "" : " ", 100.0 * l.los_slots / a.slots);
  }
  std::fprintf(stderr, "channel generate: %s, %d users x %d slots (seed %llu, ns-3 %s) -> %s in "
               "%.1f s; line of sight: %s\n", a.scenario.c_str(), trace.users, trace.slots,
               static_cast<unsigned long long>(seed), trace.ns3_version.c_str(), a.out.c_str(), s,
               los.c_str());
  return 0;
}

}  // namespace
}  // namespace dtec::ns3gen

int main(int argc, char** argv) {
  using namespace dtec::ns3gen;
  Args a;
  CLI::App app{"dtec channel generate: a channel trace from ns-3's 3GPP TR 38.901 indoor "
               "channel (docs/channel-traces.md)"};
  app.add_option("--scenario", a.scenario, "3GPP indoor scenario")
      ->required()->check(CLI::IsMember({"InH-OfficeOpen", "InH-OfficeMixed"}));
  app.add_option("--users", a.users, "K (default: the configuration's system.users)")
      ->check(CLI::Range(1, 1 << 16));
  app.add_option("--slots", a.slots, "N, slots of the trace")->required()->check(CLI::Range(1, 1 << 30));
  app.add_option("--seed", a.seed, "seed of ns-3's streams")->required();
  app.add_option("--out", a.out, "the trace file to write")->required();
  app.add_option("--config", a.config, "configuration: positions, frequency, band, slot and window");
  app.add_option("--set", a.sets, "override a configuration key, e.g. system.user_placement=extend_uniform");
  app.add_option("--frequency-hz", a.frequency_hz, "carrier (default world.carrier_frequency_hz)")
      ->check(CLI::Range(0.5e9, 100e9));
  app.add_option("--bandwidth-hz", a.bandwidth_hz, "band the sub-bands split (default the cell's: system.bandwidth_max_hz, scaled by system.resource_scaling)")
      ->check(CLI::Range(1e3, 1e9));
  app.add_option("--speed-mps", a.speed_mps, "the users' speed (default world.user_speed_mps)")
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--motion-half-width-m", a.motion_half_width_m,
                 "each user moves within ±this (x and y) of their position")->check(CLI::Range(0.0, 10.0));
  app.add_option("--direction-change-s", a.direction_change_s, "a new walking direction every this long")
      ->check(CLI::Range(0.01, 1000.0));
  app.add_option("--bs-height-m", a.bs_height_m, "the AP's height (ceiling)")->check(CLI::Range(0.5, 20.0));
  app.add_option("--ue-height-m", a.ue_height_m, "the headset's height")->check(CLI::Range(0.5, 3.0));
  app.add_option("--sub-slots", a.sub_slots, "samples in time over the delivery window")->check(CLI::Range(1, 64));
  app.add_option("--sub-bands", a.sub_bands, "samples in frequency across the band")->check(CLI::Range(1, 64));
  app.add_option("--update-slots", a.update_slots,
                 "slots between redraws of the LoS/NLoS condition and the clusters")->check(CLI::Range(1, 1 << 20));
  app.add_option("--workers", a.workers, "processes sharing the users (the bytes do not depend on it)")
      ->check(CLI::Range(1, 64));
  try {
    app.parse(argc, argv);
    return run(a);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "dtec channel generate: %s\n", e.what());
    return dtec::kExitBadInput;
  } catch (const dtec::InputError& e) {
    std::fprintf(stderr, "dtec channel generate: %s\n", e.what());
    return dtec::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dtec channel generate: internal error: %s\n", e.what());
    return dtec::kExitInternal;
  }
}
