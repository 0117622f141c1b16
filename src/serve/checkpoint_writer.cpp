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
    writes_.put(owner, Entry{std::move(job), std::move(done)});
  }
  work_cv_.notify_one();
}

void CheckpointWriter::prepare(const void* owner, std::size_t bytes, Prepared done) {
  {
    std::lock_guard lock(mu_);
    preparations_.put(owner, Preparation{bytes, std::move(done)});
  }
  work_cv_.notify_one();
}

void CheckpointWriter::wait_idle(const void* owner) {
  std::unique_lock lock(mu_);
  idle_cv_.wait(lock, [&] {
    return writing_ != owner && !writes_.items.contains(owner) &&
           !preparations_.items.contains(owner);
  });
}

template <class Work>
void CheckpointWriter::run_unlocked(std::unique_lock<std::mutex>& lock, const void* owner,
                                    Work&& work) {
  writing_ = owner;
  lock.unlock();
  work();
  lock.lock();
  writing_ = nullptr;
  idle_cv_.notify_all();
}

void CheckpointWriter::write(Entry& e) {
  // Logged as its write begins and once it is whole, so that the log says
  // which file a restart reads: the last written, or the one whose write a
  // kill fell into after its rename (docs/serve.md).
  const std::uint64_t hash = e.job.logged ? bin::fnv1a64(e.job.payload) : 0;
  if (e.job.logged) {
    spdlog::info("event=checkpoint session={} next_slot={} state_hash={:016x}", e.job.session_id,
                 e.job.durable_slot, hash);
  }
  bool written = true;
  try {
    experiment::write_checkpoint(e.job.path, e.job.payload);
    if (e.job.logged) {
      spdlog::info("event=checkpoint_written session={} next_slot={} state_hash={:016x}",
                   e.job.session_id, e.job.durable_slot, hash);
    }
  } catch (const std::exception& ex) {
    // The session serves on from its older checkpoint (dtec_checkpoint_age_seconds grows).
    spdlog::error("event=checkpoint_failed session={} error=\"{}\"", e.job.session_id, ex.what());
    written = false;
  }
  e.done(std::move(e.job.payload), e.job.durable_slot, written);
}

void CheckpointWriter::write_forever() {
  util::lower_this_threads_priority();
  std::unique_lock lock(mu_);
  for (;;) {
    work_cv_.wait(lock, [this] {
      return stop_ || !writes_.order.empty() || !preparations_.order.empty();
    });
    if (!writes_.order.empty()) {  // writes first: they make state durable
      auto w = writes_.take();  // (no structured binding: clang 14 cannot capture one)
      run_unlocked(lock, w.first, [&] { write(w.second); });
    } else if (!preparations_.order.empty()) {
      auto p = preparations_.take();
      // Every page written, so every page faulted in here.
      run_unlocked(lock, p.first, [&] { p.second.done(std::string(p.second.bytes, '\0')); });
    } else {
      return;  // stopped, everything written
    }
  }
}

}  // namespace dtec::serve
