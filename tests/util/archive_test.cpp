// The checkpoint archive: one description of a state serves save and load,
// the bytes are the memory image the format promises, and reading is strict.
#include "dtec/util/archive.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace dtec::bin {
namespace {

/// A component as checkpointed code writes one: its state described once.
struct Thing {
  std::uint32_t version = 3;
  double x = 0;
  std::vector<float> v;
  std::string name;
  std::array<std::int32_t, 2> pair{};
  std::vector<std::uint64_t> raw = std::vector<std::uint64_t>(2);

  template <class A, class Self>
  static void visit_state(A& a, Self& self) {
    a.expect("version", std::uint32_t{3});
    a.field("x", self.x);
    a.field("values", self.v, exactly(3));
    a.field("name", self.name);
    a.field("pair", self.pair);
    a.items("raw", std::span(self.raw));
  }
};

std::string saved(const Thing& t) {
  std::ostringstream out(std::ios::binary);
  ArchiveWriter a(out, "thing save");
  Thing::visit_state(a, t);
  return out.str();
}

void load(const std::string& bytes, Thing& t) {
  std::istringstream in(bytes, std::ios::binary);
  ArchiveReader a(in, "thing load");
  Thing::visit_state(a, t);
}

Thing example() {
  Thing t;
  t.x = 2.5;
  t.v = {1.0f, -2.0f, 3.5f};
  t.name = "fper";
  t.pair = {-7, 9};
  t.raw = {11, 12};
  return t;
}

template <class T>
std::string image(const T& v) {
  return std::string(reinterpret_cast<const char*>(&v), sizeof(T));
}

TEST(Archive, WritesTheMemoryImageWithLengthPrefixes) {
  const Thing t = example();
  std::string want = image(std::uint32_t{3}) + image(2.5) + image(std::uint64_t{3});
  for (float f : t.v) want += image(f);
  want += image(std::uint64_t{4}) + "fper" + image(t.pair) + image(std::uint64_t{11}) +
          image(std::uint64_t{12});
  EXPECT_EQ(saved(t), want);
}

TEST(Archive, RoundTrips) {
  Thing back;
  load(saved(example()), back);
  EXPECT_EQ(back.x, 2.5);
  EXPECT_EQ(back.v, example().v);
  EXPECT_EQ(back.name, "fper");
  EXPECT_EQ(back.pair, example().pair);
  EXPECT_EQ(back.raw, example().raw);
}

/// Loading `bytes` throws std::runtime_error whose message holds `part`.
void expect_rejected(const std::string& bytes, const std::string& part) {
  Thing t;
  try {
    load(bytes, t);
    ADD_FAILURE() << "accepted; expected an error about " << part;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(Archive, ReadingIsStrictAndNamesTheField) {
  const std::string good = saved(example());
  expect_rejected("", "thing load: truncated inside version");
  expect_rejected(good.substr(0, 6), "thing load: truncated inside x");
  expect_rejected(good.substr(0, good.size() - 1), "thing load: truncated inside raw");
  std::string other_version = good;
  other_version[0] = 4;
  expect_rejected(other_version, "thing load: version is 4, expected 3");
  Thing longer = example();
  longer.v.push_back(5);
  expect_rejected(saved(longer), "thing load: values has 4 entries, expected 3");
  std::string huge_name = good;
  const std::size_t name_at = 4 + 8 + 8 + 3 * 4;
  huge_name.replace(name_at, 8, image(std::uint64_t{1} << 40));
  expect_rejected(huge_name, "thing load: name has 1099511627776 entries, expected at most");
}

TEST(Archive, ExpectExplainsWithTheComponentsWords) {
  std::ostringstream out(std::ios::binary);
  ArchiveWriter w(out, "save");
  w.expect("magic", std::array<char, 4>{'a', 'b', 'c', 'd'});
  std::istringstream in(out.str(), std::ios::binary);
  ArchiveReader r(in, "load");
  try {
    r.expect("magic", std::array<char, 4>{'w', 'x', 'y', 'z'},
             [](const auto&) { return std::string("not a thing (bad magic)"); });
    ADD_FAILURE() << "accepted another magic";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "load: not a thing (bad magic)");
  }
}

}  // namespace
}  // namespace dtec::bin
