#include "dtec/util/sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace dtec::bin {
namespace {

bool valid_tag_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == ' ' || c == '_' || c == '-';
}

/// Reads the payload's headers, each bounded by the bytes left.
class HeaderCursor {
public:
  explicit HeaderCursor(std::string_view payload) : data_(payload) {}

  bool done() const { return at_ == data_.size(); }
  std::size_t at() const { return at_; }
  std::size_t left() const { return data_.size() - at_; }

  template <class T>
  bool take(T& v) {
    if (left() < sizeof(T)) return false;
    std::memcpy(&v, data_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  std::string_view take_bytes(std::size_t n) {
    const std::string_view s = data_.substr(at_, n);
    at_ += n;
    return s;
  }

private:
  std::string_view data_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<Section> list_sections(std::string_view payload) {
  std::vector<Section> sections;
  HeaderCursor c(payload);
  while (!c.done()) {
    const std::size_t start = c.at();
    // A header that does not parse is not a section: name where it is, and
    // what came before, since that is usually where the damage is.
    auto not_a_section = [&](const std::string& why) {
      throw std::runtime_error(fmt::format(
          "not a section at byte {} ({}): {}", start,
          sections.empty() ? "the first" : "after section " + sections.back().tag, why));
    };
    std::uint64_t tag_size = 0;
    if (!c.take(tag_size)) not_a_section(fmt::format("{} bytes, shorter than a header", c.left()));
    if (tag_size == 0 || tag_size > kMaxTag) {
      not_a_section(fmt::format("tag of {} characters (1 to {})", tag_size, kMaxTag));
    }
    if (c.left() < tag_size) not_a_section("header cut short");
    Section s;
    s.tag = std::string(c.take_bytes(static_cast<std::size_t>(tag_size)));
    if (!std::all_of(s.tag.begin(), s.tag.end(), valid_tag_char)) {
      not_a_section("the tag is not lower-case letters, digits, '_', '-' or spaces");
    }
    std::uint64_t size = 0;
    if (!c.take(s.version) || !c.take(size)) not_a_section("header of section " + s.tag + " cut short");
    if (size > c.left()) {
      throw std::runtime_error(fmt::format("section {}: truncated ({} bytes announced, {} left)",
                                           s.tag, size, c.left()));
    }
    for (const Section& other : sections) {
      if (other.tag == s.tag) throw std::runtime_error("section " + s.tag + ": appears twice");
    }
    s.offset = c.at();
    s.size = static_cast<std::size_t>(size);
    c.take_bytes(s.size);
    sections.push_back(std::move(s));
  }
  return sections;
}

SectionWriter::SectionWriter(std::string buffer) {
  buffer.clear();  // keeps the capacity: the stream writes into it
  out_ = std::ostringstream(std::move(buffer));
}

std::streampos SectionWriter::begin(std::string_view tag, std::uint32_t version) {
  // The writer's tags are constants: one the reader would refuse is a bug.
  if (tag.empty() || tag.size() > kMaxTag || !std::all_of(tag.begin(), tag.end(), valid_tag_char)) {
    throw std::logic_error(fmt::format("SectionWriter: invalid tag '{}'", tag));
  }
  ArchiveWriter header(out_, "section header");
  header.field("tag", std::string(tag));
  header.field("version", version);
  const std::streampos size_at = out_.tellp();
  header.field("size", std::uint64_t{0});
  return size_at;
}

void SectionWriter::end(std::streampos size_at) {
  const std::streampos body_end = out_.tellp();
  const auto size = static_cast<std::uint64_t>(body_end - size_at) - sizeof(std::uint64_t);
  out_.seekp(size_at);
  ArchiveWriter(out_, "section header").field("size", size);
  out_.seekp(body_end);
}

SectionReader::SectionReader(std::string_view payload)
    : payload_(payload), sections_(list_sections(payload)), read_(sections_.size(), false) {}

const Section* SectionReader::find(std::string_view tag) const {
  for (const Section& s : sections_) {
    if (s.tag == tag) return &s;
  }
  return nullptr;
}

std::string SectionReader::tags() const {
  std::string all;
  for (const Section& s : sections_) all += (all.empty() ? "" : ", ") + s.tag;
  return all.empty() ? "none" : all;
}

const Section& SectionReader::open(std::string_view tag, std::uint32_t version) {
  const Section* s = find(tag);
  if (s == nullptr) {
    throw std::runtime_error(fmt::format("no section {} (the sections are: {})", tag, tags()));
  }
  if (s->version != version) {
    fail(tag, fmt::format("format version {}, this dtec reads version {}", s->version, version));
  }
  read_[static_cast<std::size_t>(s - sections_.data())] = true;
  return *s;
}

void SectionReader::close(const Section& s, const Body& body) const {
  if (body.left() > 0) {
    fail(s.tag, fmt::format("{} bytes after its last field", body.left()));
  }
}

void SectionReader::rethrow_in(const Section& s, const std::runtime_error& e) {
  // The archive's own messages name the section already; a component's
  // (an agent's, a buffer's) get it in front.
  const std::string prefix = "section " + s.tag + ": ";
  const std::string what = e.what();
  throw std::runtime_error(what.starts_with(prefix) ? what : prefix + what);
}

void SectionReader::fail(std::string_view tag, const std::string& message) const {
  throw std::runtime_error(fmt::format("section {}: {}", tag, message));
}

void SectionReader::expect_all_read(std::string_view what) const {
  for (std::size_t i = 0; i < sections_.size(); ++i) {
    if (!read_[i]) fail(sections_[i].tag, fmt::format("not part of {}", what));
  }
}

}  // namespace dtec::bin
