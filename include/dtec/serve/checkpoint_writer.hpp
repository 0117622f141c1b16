#pragma once
/// The server's checkpoint writer (docs/serve.md, "Checkpoints"): one thread
/// that writes the sessions' checkpoints, each taken by its session at the
/// instant the checkpoint names, so that the write and its fsyncs are off
/// every decision path. One thread for all sessions, at the lowest nice
/// level: 64 writers of their own, runnable at once at a round's end,
/// outweighed the decisions' threads and delayed them by hundreds of
/// milliseconds; one is outweighed by any of them. A session's newer
/// checkpoint replaces its one not yet begun, so at most one per session
/// waits. It also prepares a learner's next payload storage (prepare()),
/// faulted in here rather than on the decision path.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace dtec::serve {

class CheckpointWriter {
public:
  struct Job {
    std::filesystem::path path;
    std::string payload;
    std::int64_t durable_slot = 0;  ///< the first report this state has not seen
    bool logged = false;            ///< logged with its hash as its write begins
    std::string session_id;
  };
  /// On the writer thread once the job's write ended (`written`: whole and
  /// renamed into place), handed back the payload's storage for reuse.
  using Done = std::function<void(std::string&& storage, std::int64_t durable_slot, bool written)>;

  CheckpointWriter();
  /// Writes everything queued, then stops.
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  /// On the writer thread: storage of `bytes` bytes, every page touched.
  using Prepared = std::function<void(std::string&& storage)>;

  /// Queues `job` for `owner`, replacing the owner's job not yet begun.
  void submit(const void* owner, Job job, Done done);
  /// Queues the making of `owner`'s next payload storage, after any write:
  /// its pages faulted in by this thread (a fresh payload of megabytes
  /// faulted in by a session thread at a round's end delayed that round's
  /// first decisions by milliseconds each), shortly before it is used (a
  /// buffer kept resident between rounds is memory a proactive-reclaim
  /// daemon scans as cold; docs/serve.md). At most one per owner waits.
  void prepare(const void* owner, std::size_t bytes, Prepared done);
  /// Returns once `owner` has nothing queued or being written. Not with a
  /// lock held that `done` takes.
  void wait_idle(const void* owner);

private:
  struct Entry {
    Job job;
    Done done;
  };
  struct Preparation {
    std::size_t bytes = 0;
    Prepared done;
  };
  /// Work waiting, at most one item per owner (a newer one replaces it),
  /// taken in the order the owners first queued.
  template <class Item>
  struct PerOwner {
    std::deque<const void*> order;
    std::map<const void*, Item> items;
    void put(const void* owner, Item item) {
      auto [it, added] = items.try_emplace(owner);
      it->second = std::move(item);
      if (added) order.push_back(owner);
    }
    /// The first owner's item, removed (order not empty).
    std::pair<const void*, Item> take() {
      const void* owner = order.front();
      order.pop_front();
      return {owner, std::move(items.extract(owner).mapped())};
    }
  };
  void write_forever();
  /// Runs `work` for `owner` with mu_ released (`lock` holds it), marked as
  /// the owner's work in progress for wait_idle.
  template <class Work>
  void run_unlocked(std::unique_lock<std::mutex>& lock, const void* owner, Work&& work);
  void write(Entry& e);

  std::mutex mu_;
  std::condition_variable work_cv_, idle_cv_;
  PerOwner<Entry> writes_;
  PerOwner<Preparation> preparations_;
  const void* writing_ = nullptr;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace dtec::serve
