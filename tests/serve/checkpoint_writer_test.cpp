// The server's checkpoint writer: a submitted payload is written whole and
// reported with its durable slot; a newer job of the same session replaces
// one not yet begun; a prepared storage has every byte set; wait_idle waits
// for both kinds of work.
#include "dtec/serve/checkpoint_writer.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>

#include "dtec/experiment/checkpoint.hpp"

namespace dtec::serve {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("dtec-writer-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                    "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(CheckpointWriter, WritesThePayloadWholeAndReportsItsDurableSlot) {
  const auto dir = scratch("write");
  CheckpointWriter writer;
  const int owner = 0;
  std::int64_t durable = -1;
  bool written = false;
  std::string back;
  CheckpointWriter::Job job;
  job.path = dir / "s.ckpt";
  job.payload = std::string(100000, 'x');
  job.durable_slot = 7;
  job.session_id = std::string(1, 's');  // (not = "s": a GCC 12 -Wrestrict false positive)
  writer.submit(&owner, std::move(job), [&](std::string&& storage, std::int64_t d, bool ok) {
    back = std::move(storage);
    durable = d;
    written = ok;
  });
  writer.wait_idle(&owner);
  EXPECT_TRUE(written);
  EXPECT_EQ(durable, 7);
  EXPECT_EQ(back.size(), 100000u);  // the storage comes back for reuse
  EXPECT_EQ(experiment::read_checkpoint(dir / "s.ckpt"), std::string(100000, 'x'));
  std::filesystem::remove_all(dir);
}

TEST(CheckpointWriter, PreparesStorageWithEveryByteSet) {
  CheckpointWriter writer;
  const int a = 0, b = 0;
  std::string got_a, got_b;
  writer.prepare(&a, 3u << 20, [&](std::string&& s) { got_a = std::move(s); });
  writer.prepare(&b, 10, [&](std::string&& s) { got_b = std::move(s); });
  writer.wait_idle(&a);
  writer.wait_idle(&b);
  ASSERT_EQ(got_a.size(), 3u << 20);
  EXPECT_EQ(got_a.find_first_not_of('\0'), std::string::npos);
  EXPECT_EQ(got_b, std::string(10, '\0'));
}

TEST(CheckpointWriter, AFailedWriteIsReportedAndTheWriterCarriesOn) {
  const auto dir = scratch("fail");
  CheckpointWriter writer;
  const int owner = 0;
  std::atomic<int> failures = 0, successes = 0;
  const auto done = [&](std::string&&, std::int64_t, bool ok) { ++(ok ? successes : failures); };
  CheckpointWriter::Job bad;
  bad.path = dir / "missing-directory" / "s.ckpt";
  bad.payload = std::string(1, 'p');
  writer.submit(&owner, std::move(bad), done);
  writer.wait_idle(&owner);
  CheckpointWriter::Job good;
  good.path = dir / "s.ckpt";
  good.payload = std::string(1, 'q');
  writer.submit(&owner, std::move(good), done);
  writer.wait_idle(&owner);
  EXPECT_EQ(failures.load(), 1);
  EXPECT_EQ(successes.load(), 1);
  EXPECT_EQ(experiment::read_checkpoint(dir / "s.ckpt"), "q");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dtec::serve
