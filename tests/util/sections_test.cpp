// Checkpoint sections: a payload is found, checked and skipped section by
// section, and every complaint names the section at fault.
#include "dtec/util/sections.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace dtec::bin {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

/// Sections "alpha" (version 1: a double and a string) and "beta" (version
/// 2: a vector).
std::string two_sections() {
  SectionWriter out;
  out.add("alpha", 1, [](ArchiveWriter& a) {
    a.field("x", 2.5);
    a.field("name", std::string("fper"));
  });
  out.add("beta", 2, [](ArchiveWriter& a) { a.field("v", std::vector<float>{1, 2, 3}); });
  return out.payload();
}

template <class T>
std::string image(const T& v) {
  return std::string(reinterpret_cast<const char*>(&v), sizeof(T));
}

/// A section written by hand: tag, version, size, body.
std::string section(const std::string& tag, std::uint32_t version, const std::string& body) {
  return image(std::uint64_t{tag.size()}) + tag + image(version) + image(std::uint64_t{body.size()}) +
         body;
}

TEST(Sections, TheLayoutIsTagVersionSizeBody) {
  const std::string body = image(2.5) + image(std::uint64_t{4}) + "fper";
  const std::string beta = image(std::uint64_t{3}) + image(1.0f) + image(2.0f) + image(3.0f);
  EXPECT_EQ(two_sections(), section("alpha", 1, body) + section("beta", 2, beta));
  const auto listed = list_sections(two_sections());
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_EQ(listed[0].tag, "alpha");
  EXPECT_EQ(listed[0].version, 1u);
  EXPECT_EQ(listed[0].offset, 8u + 5 + 4 + 8);
  EXPECT_EQ(listed[0].size, body.size());
  EXPECT_EQ(listed[1].tag, "beta");
  EXPECT_EQ(listed[1].version, 2u);
}

TEST(Sections, AReaderFindsSectionsByTagInAnyOrderAndSkipsTheOthers) {
  const std::string payload = two_sections();
  SectionReader in(payload);
  EXPECT_TRUE(in.contains("alpha"));
  EXPECT_FALSE(in.contains("gamma"));
  std::vector<float> v;
  in.read("beta", 2, [&](ArchiveReader& a) { a.field("v", v); });
  EXPECT_EQ(v, (std::vector<float>{1, 2, 3}));
  // alpha is skipped; a reader that must have read everything says so.
  EXPECT_EQ(message_of([&] { in.expect_all_read("a test payload"); }),
            "section alpha: not part of a test payload");
  double x = 0;
  std::string name;
  in.read("alpha", 1, [&](ArchiveReader& a) {
    a.field("x", x);
    a.field("name", name);
  });
  EXPECT_EQ(x, 2.5);
  EXPECT_EQ(name, "fper");
  EXPECT_NO_THROW(in.expect_all_read("a test payload"));
}

TEST(Sections, EveryComplaintNamesTheSection) {
  const std::string payload = two_sections();
  auto read_alpha = [&](std::uint32_t version, const std::function<void(ArchiveReader&)>& f) {
    return message_of([&] {
      SectionReader in(payload);
      in.read("alpha", version, f);
    });
  };
  EXPECT_EQ(read_alpha(2, [](ArchiveReader&) {}),
            "section alpha: format version 1, this dtec reads version 2");
  EXPECT_EQ(read_alpha(1, [](ArchiveReader& a) { a.expect("x", 3.5); }),
            "section alpha: x is 2.5, expected 3.5");
  EXPECT_EQ(read_alpha(1,
                       [](ArchiveReader& a) {
                         double x = 0;
                         a.field("x", x);
                       }),
            "section alpha: 12 bytes after its last field");
  EXPECT_EQ(read_alpha(1,
                       [](ArchiveReader& a) {
                         std::vector<double> v(3);
                         a.items("three doubles", std::span(v));
                       }),
            "section alpha: truncated inside three doubles");
  // A component's own message gets the section in front.
  EXPECT_EQ(read_alpha(1, [](ArchiveReader&) { throw std::runtime_error("agent: bad"); }),
            "section alpha: agent: bad");
  EXPECT_EQ(message_of([&] { SectionReader(payload).read("gamma", 1, [](ArchiveReader&) {}); }),
            "no section gamma (the sections are: alpha, beta)");
  EXPECT_EQ(message_of([&] { SectionReader(payload).fail("beta", "does not fit alpha"); }),
            "section beta: does not fit alpha");
}

TEST(Sections, APayloadThatIsNotAListOfSectionsIsRefused) {
  const std::string payload = two_sections();
  EXPECT_EQ(message_of([&] { list_sections(payload.substr(0, payload.size() - 2)); }),
            "section beta: truncated (20 bytes announced, 18 left)");
  EXPECT_EQ(message_of([&] { list_sections(payload + "extra"); }),
            "not a section at byte " + std::to_string(payload.size()) +
                " (after section beta): 5 bytes, shorter than a header");
  EXPECT_EQ(message_of([&] { list_sections(std::string(64, '\xff')); }),
            "not a section at byte 0 (the first): tag of 18446744073709551615 characters (1 to "
            "64)");
  EXPECT_EQ(message_of([&] { list_sections(section("Bad!", 1, "")); }),
            "not a section at byte 0 (the first): the tag is not lower-case letters, digits, '_', "
            "'-' or spaces");
  EXPECT_EQ(message_of([&] { list_sections(image(std::uint64_t{5}) + "alpha" + "\x01"); }),
            "not a section at byte 0 (the first): header of section alpha cut short");
  EXPECT_EQ(message_of([&] { list_sections(payload + section("alpha", 1, "")); }),
            "section alpha: appears twice");
  EXPECT_TRUE(list_sections("").empty());
  EXPECT_THROW(SectionWriter().add("Not a tag", 1, [](ArchiveWriter&) {}), std::logic_error);
}

}  // namespace
}  // namespace dtec::bin
