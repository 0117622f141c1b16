// system.resource_scaling and system.resource_reference_users: the cell's
// budgets (SystemConfig::bandwidth_budget_hz, cpu_budget_hz) at K users,
// their round trip through the resolved file, and their bad values.
#include <gtest/gtest.h>

#include <string>

#include "dtec/config/config.hpp"
#include "dtec/util/error.hpp"

namespace dtec {
namespace {

Config at_users(int users, ResourceScaling scaling) {
  Config c = default_config();
  c.system.users = users;
  c.system.user_placement = UserPlacement::kExtendUniform;
  c.system.resource_scaling = scaling;
  validate(c);
  return c;
}

TEST(ResourceScaling, PerUserDoublesTheBudgetsFromFourToEightUsers) {
  const Config four = at_users(4, ResourceScaling::kPerUser);
  const Config eight = at_users(8, ResourceScaling::kPerUser);
  // resource_reference_users = 4: at K = 4 the budgets are the configured ones.
  EXPECT_DOUBLE_EQ(four.system.bandwidth_budget_hz(), four.system.bandwidth_max_hz);
  EXPECT_DOUBLE_EQ(four.system.cpu_budget_hz(), four.system.cpu_max_hz);
  EXPECT_DOUBLE_EQ(eight.system.bandwidth_budget_hz(), 2 * four.system.bandwidth_budget_hz());
  EXPECT_DOUBLE_EQ(eight.system.cpu_budget_hz(), 2 * four.system.cpu_budget_hz());
  // At K = 64 each user keeps the reference share: B_max / 4 Hz.
  const Config many = at_users(64, ResourceScaling::kPerUser);
  EXPECT_DOUBLE_EQ(many.system.bandwidth_budget_hz() / 64, many.system.bandwidth_max_hz / 4);
  EXPECT_DOUBLE_EQ(many.system.cpu_budget_hz() / 64, many.system.cpu_max_hz / 4);
}

TEST(ResourceScaling, FixedKeepsTheConfiguredBudgetsAtAnyK) {
  EXPECT_EQ(default_config().system.resource_scaling, ResourceScaling::kFixed);
  for (const int users : {1, 4, 8, 64}) {
    const Config c = at_users(users, ResourceScaling::kFixed);
    EXPECT_EQ(c.system.bandwidth_budget_hz(), c.system.bandwidth_max_hz) << users;
    EXPECT_EQ(c.system.cpu_budget_hz(), c.system.cpu_max_hz) << users;
  }
}

TEST(ResourceScaling, ReferenceUsersSetsTheScale) {
  Config c = at_users(8, ResourceScaling::kPerUser);
  c.system.resource_reference_users = 2;
  EXPECT_DOUBLE_EQ(c.system.bandwidth_budget_hz(), 4 * c.system.bandwidth_max_hz);
  EXPECT_DOUBLE_EQ(c.system.cpu_budget_hz(), 4 * c.system.cpu_max_hz);
}

TEST(ResourceScaling, KeysRoundTripThroughTheResolvedFile) {
  const Config c = parse_config(
      "[system]\nusers = 8\nuser_placement = \"extend_uniform\"\nresource_scaling = \"per_user\"\n"
      "resource_reference_users = 2\n",
      "s.toml");
  EXPECT_EQ(c.system.resource_scaling, ResourceScaling::kPerUser);
  EXPECT_EQ(c.system.resource_reference_users, 2);
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("resource_scaling = \"per_user\""), std::string::npos) << text;
  EXPECT_NE(text.find("resource_reference_users = 2"), std::string::npos) << text;
  const Config back = parse_config(text, "resolved.toml");
  EXPECT_EQ(back.system.resource_scaling, ResourceScaling::kPerUser);
  EXPECT_EQ(back.system.resource_reference_users, 2);
  EXPECT_EQ(to_toml(back), text);
  EXPECT_DOUBLE_EQ(back.system.bandwidth_budget_hz(), c.system.bandwidth_budget_hz());
  // The same keys as overrides.
  const Config o = apply_overrides(default_config(), {"system.resource_scaling=per_user",
                                                      "system.resource_reference_users=2"});
  EXPECT_EQ(o.system.resource_scaling, ResourceScaling::kPerUser);
  EXPECT_EQ(o.system.resource_reference_users, 2);
}

struct BadScaling {
  const char* text;
  const char* message_part;
};

class ResourceScalingBad : public ::testing::TestWithParam<BadScaling> {};

TEST_P(ResourceScalingBad, IsAnInputErrorNamingTheKey) {
  try {
    parse_config(GetParam().text, "bad.toml");
    FAIL() << "accepted: " << GetParam().text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().message_part), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ResourceScalingBad,
    ::testing::Values(
        BadScaling{"[system]\nresource_scaling = \"x\"\n",
                   "bad.toml:2: system.resource_scaling: expected one of \"fixed\", \"per_user\", "
                   "got \"x\""},
        BadScaling{"[system]\nresource_reference_users = 0\n",
                   "bad.toml:2: system.resource_reference_users: expected an integer in [1"},
        BadScaling{"[system]\nresource_reference_users = 2.5\n",
                   "system.resource_reference_users: expected an integer"}));

TEST(ResourceScaling, BadOverrideNamesTheKey) {
  for (const char* set : {"system.resource_scaling=x", "system.resource_reference_users=0"}) {
    try {
      apply_overrides(default_config(), {set});
      FAIL() << "accepted: " << set;
    } catch (const InputError& e) {
      const std::string key = std::string(set).substr(0, std::string(set).find('='));
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace dtec
