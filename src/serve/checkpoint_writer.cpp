#include "dtec/serve/checkpoint_writer.hpp"

#include <spdlog/spdlog.h>

#include "dtec/experiment/checkpoint.hpp"
#include "dtec/util/binary_io.hpp"
#include "dtec/util/thread_priority.hpp"

namespace dtec::serve {

CheckpointWriter::CheckpointWriter() : thread_([this] { write_forever(); }) {}

CheckpointWriter::~CheckpointWriter() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
  }
  work_cv_.notify_all();
  thread_.join();
}

void CheckpointWriter::submit(const void* owner, Job job, Done done) {
  {
    std::lock_guard lock(mu_);
    auto [it, added] = queued_.try_emplace(owner);
    it->second = Entry{std::move(job), std::move(done)};
    if (added) order_.push_back(owner);
  }
  work_cv_.notify_one();
}

void CheckpointWriter::prepare(const void* owner, std::size_t bytes, Prepared done) {
  {
    std::lock_guard lock(mu_);
    auto [it, added] = preparing_.try_emplace(owner);
    it->second = Preparation{bytes, std::move(done)};
    if (added) prepare_order_.push_back(owner);
  }
  work_cv_.notify_one();
}

void CheckpointWriter::wait_idle(const void* owner) {
  std::unique_lock lock(mu_);
  idle_cv_.wait(lock, [&] {
    return writing_ != owner && !queued_.contains(owner) && !preparing_.contains(owner);
  });
}

void CheckpointWriter::write_forever() {
  util::lower_this_threads_priority();
  std::unique_lock lock(mu_);
  for (;;) {
    work_cv_.wait(lock, [this] { return stop_ || !order_.empty() || !prepare_order_.empty(); });
    if (order_.empty() && !prepare_order_.empty()) {  // writes first: they make state durable
      const void* owner = prepare_order_.front();
      prepare_order_.pop_front();
      auto node = preparing_.extract(owner);
      writing_ = owner;
      lock.unlock();
      std::string storage(node.mapped().bytes, '\0');  // writes every page
      node.mapped().done(std::move(storage));
      lock.lock();
      writing_ = nullptr;
      idle_cv_.notify_all();
      continue;
    }
    if (order_.empty()) return;  // stopped, everything written
    const void* owner = order_.front();
    order_.pop_front();
    auto node = queued_.extract(owner);
    Entry e = std::move(node.mapped());
    writing_ = owner;
    lock.unlock();
    // Logged as its write begins, so that a file read back is always one
    // logged: the last, or the one before when a kill fell inside the write.
    if (e.job.logged) {
      spdlog::info("event=checkpoint session={} next_slot={} state_hash={:016x}", e.job.session_id,
                   e.job.durable_slot, bin::fnv1a64(e.job.payload));
    }
    bool written = true;
    try {
      experiment::write_checkpoint(e.job.path, e.job.payload);
    } catch (const std::exception& ex) {
      // The session serves on from its older checkpoint (dtec_checkpoint_age_seconds grows).
      spdlog::error("event=checkpoint_failed session={} error=\"{}\"", e.job.session_id, ex.what());
      written = false;
    }
    e.done(std::move(e.job.payload), e.job.durable_slot, written);
    lock.lock();
    writing_ = nullptr;
    idle_cv_.notify_all();
  }
}

}  // namespace dtec::serve
