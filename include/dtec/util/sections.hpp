#pragma once
/// A checkpoint payload as a list of tagged, versioned sections, so that a
/// reader can find one section by its tag, check its format version and
/// skip the others, and every complaint names the section.
///
/// Layout, section after section to the payload's end:
///   tag      string (u64 length, 1 to kMaxTag characters of [a-z0-9 _-])
///   version  u32, the section's own format version
///   size     u64, the body's bytes
///   body     the section's fields (util/archive.hpp)
/// No tag appears twice. Errors are std::runtime_error, "section TAG: ..."
/// where one section is at fault; the caller adds the file's name.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/util/archive.hpp"

namespace dtec::bin {

/// The longest tag a reader accepts (a corrupt length must not be believed).
inline constexpr std::size_t kMaxTag = 64;

/// One section as the payload lists it.
struct Section {
  std::string tag;
  std::uint32_t version = 0;
  std::size_t offset = 0;  ///< of the body in the payload
  std::size_t size = 0;    ///< the body's bytes
};

/// The sections of `payload` in order, without reading a body; throws if
/// the payload is not such a list (a header cut short or absurd, a body
/// longer than the bytes left, a tag twice).
std::vector<Section> list_sections(std::string_view payload);

/// Writes a payload section after section.
class SectionWriter {
public:
  SectionWriter() = default;
  /// Writing into `buffer`'s storage (its contents dropped): a writer given
  /// the capacity of the last payload of its kind copies nothing while it
  /// grows (a learner's checkpoint is megabytes, taken on a decision path).
  explicit SectionWriter(std::string buffer);

  /// Appends section `tag` of format `version`; `write(ArchiveWriter&)`
  /// writes its body.
  template <class Write>
  void add(std::string_view tag, std::uint32_t version, Write&& write) {
    const std::streampos size_at = begin(tag, version);
    const std::string context = "section " + std::string(tag);
    ArchiveWriter archive(out_, context);
    write(archive);
    end(size_at);
  }

  /// The payload written so far.
  std::string payload() const { return out_.str(); }
  /// The payload, moved out without a copy; the writer is left empty.
  std::string take_payload() { return std::move(out_).str(); }

private:
  /// Writes the header with a size to be patched; returns where the size is.
  std::streampos begin(std::string_view tag, std::uint32_t version);
  void end(std::streampos size_at);

  std::ostringstream out_;
};

/// Reads sections of a payload by tag. The payload must outlive the reader.
class SectionReader {
public:
  /// Lists the payload's sections (list_sections).
  explicit SectionReader(std::string_view payload);

  bool contains(std::string_view tag) const { return find(tag) != nullptr; }

  /// Reads section `tag` with `read(ArchiveReader&)`. Throws "section TAG:
  /// ..." if it is missing, of another format version, if `read` throws
  /// std::runtime_error, or if it leaves bytes of the body unread.
  template <class Read>
  void read(std::string_view tag, std::uint32_t version, Read&& read) {
    const Section& s = open(tag, version);
    Body body(payload_.substr(s.offset, s.size));
    std::istream in(&body);
    const std::string context = "section " + s.tag;
    ArchiveReader archive(in, context);
    try {
      read(archive);
    } catch (const std::runtime_error& e) {
      rethrow_in(s, e);
    }
    close(s, body);
  }

  /// Throws "section TAG: message": a check across sections, after they
  /// are read, that names the one at fault.
  [[noreturn]] void fail(std::string_view tag, const std::string& message) const;

  /// Throws for the first section no read() took: "section TAG: not part
  /// of `what`". What a reader that skips nothing calls last.
  void expect_all_read(std::string_view what) const;

private:
  /// The body as a read-only stream, without copying it.
  class Body : public std::streambuf {
  public:
    explicit Body(std::string_view bytes) {
      char* p = const_cast<char*>(bytes.data());  // only ever read
      setg(p, p, p + bytes.size());
    }
    std::size_t left() const { return static_cast<std::size_t>(egptr() - gptr()); }
  };

  const Section* find(std::string_view tag) const;
  const Section& open(std::string_view tag, std::uint32_t version);
  void close(const Section& s, const Body& body) const;
  [[noreturn]] static void rethrow_in(const Section& s, const std::runtime_error& e);
  std::string tags() const;

  std::string_view payload_;
  std::vector<Section> sections_;
  std::vector<bool> read_;
};

}  // namespace dtec::bin
