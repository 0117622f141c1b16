// A run's fairness outputs: metrics.csv's per-round columns agree with
// users.csv's rows, summary.json's keys are computed from those rows (not
// averaged from the rounds' indices), and a run cut and resumed from its
// checkpoint writes the same users.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "../support/temp_dir.hpp"
#include "dtec/experiment/run.hpp"
#include "dtec/experiment/summary.hpp"
#include "dtec/experiment/user_metrics.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/util/atomic_file.hpp"

namespace dtec::experiment {
namespace {

Config eight_users() {
  Config c = default_config();
  c.system.users = 8;  // a crowded cell: some users are served less than others
  c.system.user_placement = UserPlacement::kExtendUniform;
  c.system.slots_per_round = 25;
  return c;
}

RunSpec spec_of(const std::string& algorithm, int rounds) {
  RunSpec spec;
  spec.algorithm = algorithm;
  spec.profile = "paper";
  spec.rounds = rounds;
  spec.seed = 3;
  spec.checkpoint_every = 1;
  return spec;
}

TEST(FairnessOutputs, RoundsUsersAndSummaryAgree) {
  const Config c = eight_users();
  const test::TempDir dir("dtec-fairness");
  const int rounds = 4, k = c.system.users;
  const RunResult r = start_run(registry::builtin(), c, spec_of("dt-opt", rounds), dir / "run",
                                false, false);
  ASSERT_EQ(r.rounds.size(), static_cast<std::size_t>(rounds));
  ASSERT_EQ(r.users.size(), static_cast<std::size_t>(rounds * k));
  const int s = c.fairness.starvation_slots;
  bool any_unfair = false;
  for (int t = 0; t < rounds; ++t) {
    const RoundMetrics& m = r.rounds[static_cast<std::size_t>(t)];
    std::vector<double> delivered;
    int starved = 0, longest = 0;
    double delivered_sum = 0;
    for (int u = 0; u < k; ++u) {
      const UserRoundMetrics& row = r.users[static_cast<std::size_t>(t * k + u)];
      delivered.push_back(row.delivered_fraction);
      delivered_sum += row.delivered_fraction;
      starved += row.longest_starvation_slots >= s ? 1 : 0;
      longest = std::max(longest, row.longest_starvation_slots);
    }
    EXPECT_DOUBLE_EQ(m.jain_delivered, jain_index(delivered)) << t;
    EXPECT_EQ(m.starved_users, starved) << t;
    EXPECT_EQ(m.longest_starvation_slots, longest) << t;
    // Every user has the round's slots: the users' mean is the delivery rate.
    EXPECT_NEAR(delivered_sum / k, m.delivery_rate, 1e-12) << t;
    EXPECT_GE(m.jain_delivered, 1.0 / k);
    EXPECT_LE(m.jain_delivered, 1.0);
    any_unfair = any_unfair || m.jain_delivered < 1.0;
  }
  EXPECT_TRUE(any_unfair) << "eight users in one cell, all served alike in every round?";

  // users.csv: a header and one row per (round, user), read back exactly.
  const std::string users = read_file(dir / "run" / "users.csv");
  EXPECT_EQ(std::count(users.begin(), users.end(), '\n'), rounds * k + 1);
  EXPECT_EQ(users_csv(parse_users_csv(users, "users.csv", k), k), users);
  EXPECT_EQ(users, users_csv(r.users, k));

  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "run" / "summary.json"));
  for (const char* block : {"all_rounds", "last_100_rounds"}) {
    SCOPED_TRACE(block);
    const nlohmann::json& b = j.at(block);
    for (const char* key : {"reward", "latency_ms", "delivery_rate", "p95_latency_ms", "qoe",
                            "per_user_delivered_fraction", "per_user_qoe", "jain_delivered",
                            "jain_qoe", "starved_users", "longest_starvation_slots"}) {
      EXPECT_TRUE(b.contains(key)) << key;
    }
    const auto fractions = b.at("per_user_delivered_fraction").get<std::vector<double>>();
    const auto qoe = b.at("per_user_qoe").get<std::vector<double>>();
    ASSERT_EQ(fractions.size(), static_cast<std::size_t>(k));
    ASSERT_EQ(qoe.size(), static_cast<std::size_t>(k));
    double first_user = 0;
    for (int t = 0; t < rounds; ++t) first_user += r.users[static_cast<std::size_t>(t * k)].qoe;
    EXPECT_NEAR(qoe[0], first_user / rounds, 1e-12);
    // Jain's index of the users' means over the block, not the rounds' mean.
    EXPECT_DOUBLE_EQ(b.at("jain_delivered").get<double>(), jain_index(fractions));
    double mean_of_rounds = 0;
    for (const RoundMetrics& m : r.rounds) mean_of_rounds += m.jain_delivered / rounds;
    EXPECT_NE(b.at("jain_delivered").get<double>(), mean_of_rounds);
    int longest = 0;
    for (const RoundMetrics& m : r.rounds) longest = std::max(longest, m.longest_starvation_slots);
    EXPECT_EQ(b.at("longest_starvation_slots").get<int>(), longest);
    int starved = 0;
    for (int u = 0; u < k; ++u) {
      bool any = false;
      for (int t = 0; t < rounds; ++t) {
        any = any || r.users[static_cast<std::size_t>(t * k + u)].longest_starvation_slots >= s;
      }
      starved += any ? 1 : 0;
    }
    EXPECT_EQ(b.at("starved_users").get<int>(), starved);
  }
}

TEST(FairnessOutputs, ACutRunResumesToTheSameUsersCsv) {
  const Config c = eight_users();
  const test::TempDir dir("dtec-fairness-resume");
  const RunSpec spec = spec_of("dt-opt", 4);
  (void)start_run(registry::builtin(), c, spec, dir / "whole", false, false);
  struct Stop {};
  EXPECT_THROW(start_run(registry::builtin(), c, spec, dir / "cut", false, false,
                         [](int round) {
                           if (round == 1) throw Stop{};
                         }),
               Stop);
  // The checkpoint's rows reached the file with it.
  const std::string partial = read_file(dir / "cut" / "users.csv");
  const std::string whole = read_file(dir / "whole" / "users.csv");
  EXPECT_EQ(std::count(partial.begin(), partial.end(), '\n'), 2 * c.system.users + 1);
  EXPECT_EQ(whole.compare(0, partial.size(), partial), 0);
  bool finished = true;
  (void)resume_run(registry::builtin(), dir / "cut", false, &finished);
  EXPECT_FALSE(finished);
  for (const char* f : {"users.csv", "metrics.csv"}) {
    EXPECT_EQ(read_file(dir / "cut" / f), read_file(dir / "whole" / f)) << f;
  }
  auto without_wall = [&](const std::filesystem::path& p) {
    nlohmann::json j = nlohmann::json::parse(read_file(p));
    j.erase("wall_s");
    j.erase("provenance");
    return j.dump();
  };
  EXPECT_EQ(without_wall(dir / "cut" / "summary.json"), without_wall(dir / "whole" / "summary.json"));
}

}  // namespace
}  // namespace dtec::experiment
