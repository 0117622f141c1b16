// The bad-input tables of what `dtec run --resume` reads: checkpoint.bin
// (its envelope, then its sections) and run.json (the contract:
// tests/support/bad_input.hpp). Together with bad_input_test.cpp, one
// suite: BadInputs.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bad_inputs_fixture.hpp"
#include "dtec/experiment/checkpoint.hpp"
#include "dtec/util/sections.hpp"

namespace dtec {
namespace {

namespace fs = std::filesystem;
using test::BadInput;
using test::BadInputs;
using test::Place;
using test::put32;

template <class T>
std::string image(const T& v) {
  return std::string(reinterpret_cast<const char*>(&v), sizeof(T));
}

/// A checkpoint section as util/sections.hpp lays it out.
std::string section(const std::string& tag, std::uint32_t version, const std::string& body) {
  return image(std::uint64_t{tag.size()}) + tag + image(version) +
         image(std::uint64_t{body.size()}) + body;
}

/// A section of a payload as a test edits it.
struct Body {
  std::string bytes;
  std::uint32_t version = 0;
  bool keep = true;
};

/// `payload` with section `tag` edited by `edit` (its size follows).
std::string edited(const std::string& payload, const std::string& tag,
                   const std::function<void(Body&)>& edit) {
  std::string out;
  for (const bin::Section& s : bin::list_sections(payload)) {
    Body b{payload.substr(s.offset, s.size), s.version};
    if (s.tag == tag) edit(b);
    if (b.keep) out += section(s.tag, b.version, b.bytes);
  }
  return out;
}

/// Section `tag` of `payload`, header and body.
std::string section_of(const std::string& payload, const std::string& tag) {
  for (const bin::Section& s : bin::list_sections(payload)) {
    if (s.tag == tag) return section(s.tag, s.version, payload.substr(s.offset, s.size));
  }
  return {};
}

std::string sealed(const std::string& payload) { return experiment::encode_checkpoint(payload); }

TEST_F(BadInputs, Checkpoint) {
  const fs::path run = resumable_run("run", "fper-cddpg", 5);
  const fs::path other = resumable_run("other", "fper-cddpg", 6);
  const fs::path file = run / "checkpoint.bin";
  const std::string f = file.string();
  const std::string good = test::slurp(file);
  const std::string payload = experiment::decode_checkpoint(good, "good");
  std::string flipped = good, version = good, previous = good;
  flipped[flipped.size() / 2] ^= 0x5A;
  put32(version, 8, 9);
  const std::uint32_t v = experiment::kCheckpointVersion;
  put32(previous, 8, v - 1);  // a run of the build before
  const std::vector<BadInput> cases = {
      {"a directory", "", {f + ": is a directory"}, Place::kDirectory},
      {"unreadable", good, {f + ": cannot open for reading"}, Place::kUnreadable},
      {"empty", "", {f + ": not a dtec checkpoint"}},
      {"truncated", good.substr(0, good.size() - 100), {f + ": truncated or padded checkpoint"}},
      {"truncated to 10 bytes", good.substr(0, 10), {f + ": not a dtec checkpoint"}},
      {"padded", good + "x", {f + ": truncated or padded checkpoint"}},
      {"not a checkpoint", "hello world, not a checkpoint at all", {f + ": not a dtec checkpoint"}},
      {"another version", version,
       {f + ": checkpoint format version 9, this dtec reads version " + std::to_string(v)}},
      {"the previous version", previous,
       {f + ": checkpoint format version " + std::to_string(v - 1) +
        ", this dtec reads version " + std::to_string(v)}},
      {"bad checksum", flipped, {f + ": checkpoint checksum mismatch"}},
      {"another run's", test::slurp(other / "checkpoint.bin"),
       {f + ": section run: written by another run", "seed 6"}},
      // Sealed with a valid checksum: what only a bug or a hand-made file gives.
      {"payload cut short", experiment::encode_checkpoint(payload.substr(0, payload.size() - 9)),
       {f + ": section policy: truncated"}},
      {"payload with trailing data", experiment::encode_checkpoint(payload + "extra"),
       {f + ": not a section at byte", "(after section policy)"}},
      {"payload of garbage", experiment::encode_checkpoint(std::string(64, '\xff')),
       {f + ": not a section at byte 0 (the first)"}},
      {"a section of another version", sealed(edited(payload, "twin", [](Body& b) { b.version = 9; })),
       {f + ": section twin: format version 9, this dtec reads version 1"}},
      {"a section missing", sealed(edited(payload, "twin", [](Body& b) { b.keep = false; })),
       {f + ": no section twin (the sections are: run, metrics, environment, world, policy)"}},
      {"a section twice", sealed(payload + section_of(payload, "metrics")),
       {f + ": section metrics: appears twice"}},
      {"an unknown section", sealed(payload + section("notes", 1, "hello")),
       {f + ": section notes: not part of a run's checkpoint"}},
      {"a section cut short inside",
       sealed(edited(payload, "world", [](Body& b) { b.bytes.resize(b.bytes.size() - 3); })),
       {f + ": section world: truncated inside"}},
      {"a section with bytes after its fields",
       sealed(edited(payload, "environment", [](Body& b) { b.bytes += "xy"; })),
       {f + ": section environment: 2 bytes after its last field"}},
      // The first field of the world's and the twin's sections is their slot.
      {"the world at another slot than the environment",
       sealed(edited(payload, "world", [](Body& b) { put32(b.bytes, 0, 19); })),
       {f + ": section world: the world is at slot 19, the environment's section says slot 20"}},
      {"the twin in another round",
       sealed(edited(payload, "twin", [](Body& b) { put32(b.bytes, 0, 10); })),
       {f + ": section twin: the twin's round starts at slot 10"}},
  };
  test::expect_all_rejected(cases, file, [&](const std::string& prefix) {
    return dtec(prefix, "run --resume " + run.string());
  });
  EXPECT_FALSE(fs::exists(run / "summary.json"));
}

TEST_F(BadInputs, RunJsonOfResume) {
  const fs::path run = resumable_run("run", "avg", 5);
  const fs::path file = run / "run.json";
  const std::string f = file.string();
  const nlohmann::json good = nlohmann::json::parse(test::slurp(file));
  auto edited = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    return j.dump(2);
  };
  const std::vector<BadInput> cases = {
      {"missing", "", {f + ": no such file"}, Place::kMissing},
      {"a directory", "", {f + ": is a directory"}, Place::kDirectory},
      {"unreadable", good.dump(), {f + ": cannot open for reading"}, Place::kUnreadable},
      {"empty", "", {f + ":1: invalid JSON"}},
      {"truncated", good.dump(2).substr(0, 40), {f + ":", "invalid JSON"}},
      {"not an object", "[\"avg\"]", {f + ": /: expected a JSON object"}},
      {"missing key", edited([](auto& j) { j.erase("rounds"); }), {f + ": /rounds: missing"}},
      {"unknown key", edited([](auto& j) { j["colour"] = "red"; }), {f + ": /colour: unknown key"}},
      {"key given twice", "{\"rounds\": 3, \"rounds\": 4}", {f + ": /rounds: duplicate key"}},
      {"wrong type", edited([](auto& j) { j["rounds"] = "three"; }),
       {f + ": /rounds: expected an integer in [1, 100000000], got \"three\""}},
      {"out of range", edited([](auto& j) { j["rounds"] = 0; }), {f + ": /rounds: expected an integer"}},
      {"negative", edited([](auto& j) { j["checkpoint_every"] = -1; }),
       {f + ": /checkpoint_every: expected an integer in [0, 100000000], got -1"}},
      {"fractional seed", edited([](auto& j) { j["seed"] = 1.5; }), {f + ": /seed: expected an integer"}},
      {"NaN (not JSON)", "{\"rounds\": NaN}", {f + ":1: invalid JSON"}},
      {"Inf (overflowing literal)", "{\"seed\": 1e999}", {f + ": invalid JSON: number overflow"}},
      {"unknown algorithm", edited([](auto& j) { j["algorithm"] = "fper"; }),
       {f + ": /algorithm: unknown algorithm 'fper'"}},
      {"unknown profile", edited([](auto& j) { j["profile"] = "fast"; }),
       {f + ": /profile: expected paper, tuned, feedback or gated, got \"fast\""}},
      {"another dtec version", edited([](auto& j) { j["dtec_version"] = "0.0.9"; }),
       {f + ": /dtec_version: expected \"0.1.0\"", "got \"0.0.9\""}},
  };
  test::expect_all_rejected(cases, file, [&](const std::string& prefix) {
    return dtec(prefix, "run --resume " + run.string());
  });
  EXPECT_FALSE(fs::exists(run / "summary.json"));
}

}  // namespace
}  // namespace dtec
