// A session's checkpoints (docs/serve.md, "Sessions, checkpoints and
// restarts"): the payload taken at the instant it names, handed to the
// server's writer, its storage prepared ahead for a learner; and the
// payload read back by a restart.
#include <fmt/format.h>

#include <stdexcept>
#include <utility>

#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/policy_file.hpp"
#include "dtec/serve/session.hpp"
#include "dtec/util/archive.hpp"
#include "dtec/util/error.hpp"
#include "dtec/util/sections.hpp"

namespace dtec::serve {
namespace {

constexpr std::string_view kSessionSection = "session";
constexpr std::uint32_t kSessionSectionVersion = 1;

using Clock = std::chrono::steady_clock;

}  // namespace

void Session::checkpoint_locked(Phase phase) {
  if (!started_) return;  // nothing learned before slot 0
  CheckpointWriter::Job job;
  job.path = checkpoint_path_;
  // The client keeps its reports from the first one this state has not seen.
  job.durable_slot = phase == Phase::kAwaitingReport ? next_slot_ : edge_.slot() + 1;
  job.payload = checkpoint_payload(phase, job.durable_slot);
  // Round ends and a learner's checkpoints are logged with the state's hash,
  // which a restart's event=checkpoint_read repeats (docs/serve.md).
  job.logged = learning_ || next_slot_ % shape_.slots_per_round == 0;
  job.session_id = id_;
  checkpoint_taken_ = Clock::now();
  writer_.submit(this, std::move(job), [this](std::string&& storage, std::int64_t durable, bool ok) {
    checkpoint_done(std::move(storage), durable, ok);
  });
}

void Session::prepare_payload_storage() {
  std::lock_guard lock(mu_);
  // Reports still to come before the round's checkpoint (0: the next one).
  const std::int64_t spr = shape_.slots_per_round;
  const std::int64_t remaining = (spr - next_slot_ % spr) % spr;
  const std::size_t bytes = payload_bytes_ + payload_bytes_ / 8;
  if (preparing_payload_ || remaining > kPrepareSlotsAhead || spare_payload_.capacity() >= bytes) {
    return;
  }
  preparing_payload_ = true;
  writer_.prepare(this, bytes, [this](std::string&& storage) {
    std::lock_guard l(mu_);
    preparing_payload_ = false;
    if (storage.capacity() > spare_payload_.capacity()) spare_payload_ = std::move(storage);
  });
}

void Session::checkpoint_done(std::string&& storage, std::int64_t durable_slot, bool written) {
  if (learning_) {
    // Freed, here on the writer's thread: kept until the next round, a
    // learner's megabytes would be resident memory untouched for a round,
    // which a proactive-reclaim daemon scans and tries to page out (on a
    // guest without swap, in vain, for milliseconds at a time on the
    // decisions' core: docs/serve.md).
    std::string().swap(storage);
  }
  std::lock_guard lock(mu_);
  // A controller's small payload keeps its storage: no fresh pages next time.
  if (!learning_) spare_payload_ = std::move(storage);
  if (!written) return;
  durable_slot_ = durable_slot;
  last_checkpoint_ = Clock::now();
  if (on_checkpoint_) on_checkpoint_();
}

std::string Session::checkpoint_payload(Phase phase, std::int64_t durable_slot) {
  // The last payload's size, reserved: no copy while the stream grows.
  std::string buffer = std::move(spare_payload_);  // prepared, or the last one written
  buffer.reserve(payload_bytes_ + payload_bytes_ / 8);
  bin::SectionWriter out(std::move(buffer));
  out.add(kSessionSection, kSessionSectionVersion, [&](bin::ArchiveWriter& a) {
    a.field("id", id_);
    a.field("tenant", tenant_);
    a.field("config hash", config_hash_);
    a.field("algorithm", options_.algorithm);
    const auto phase_byte = static_cast<std::uint8_t>(phase);
    a.field("phase", phase_byte);
    // Awaiting a report: the slot of that report; between steps: the slot
    // to decide next (its report was recorded).
    std::int64_t next = phase == Phase::kAwaitingReport ? next_slot_ : edge_.slot();
    a.field("next slot", next);
    a.field("round stats", stats_);
    a.field("feedback", edge_.last_feedback().channel_gain);
    a.field("feedback", edge_.last_feedback().rate_bias_fraction);
    a.field("feedback", edge_.last_feedback().cpu_bias_fraction);
    // As a restored session resends it: naming this checkpoint's durable slot.
    v1::Decision last = last_decision_;
    last.set_durable_slot(durable_slot);
    a.field("last decision", last.SerializeAsString());
  });
  out.add(env::DtecEnv::kSection, env::DtecEnv::kStateVersion,
          [&](bin::ArchiveWriter& a) { env::EdgeState::visit_state(a, std::as_const(edge_)); });
  out.add(env::DtecEnv::kTwinSection, twin::DigitalTwin::kStateVersion,
          [&](bin::ArchiveWriter& a) { edge_.twin().save_state(a); });
  experiment::write_policy_section(
      out, experiment::policy_identity(*policy_, config_, policy_options()),
      *policy_);
  std::string payload = out.take_payload();
  payload_bytes_ = payload.size();
  return payload;
}

void Session::load_payload(const std::string& payload, const std::string& name) {
  try {
    bin::SectionReader in(payload);
    const auto k = bin::exactly(shape_.users);
    in.read(kSessionSection, kSessionSectionVersion, [&](bin::ArchiveReader& a) {
      a.field("id", id_);
      a.field("tenant", tenant_);
      std::string hash, algorithm, decision;
      a.field("config hash", hash);
      if (hash != config_hash_) {
        a.fail(fmt::format("a session of configuration {}, this server's is {}", hash,
                           config_hash_));
      }
      a.field("algorithm", algorithm);
      if (algorithm != options_.algorithm) {
        a.fail(fmt::format("a session of --algorithm {}, this server runs {}", algorithm,
                           options_.algorithm));
      }
      std::uint8_t phase = 0;
      a.field("phase", phase);
      if (phase > 1) a.fail("unknown phase");
      restored_phase_ = static_cast<Phase>(phase);
      if (learning_ != (restored_phase_ == Phase::kBetweenSteps)) {
        a.fail("a checkpoint of another phase than this controller's");
      }
      std::int64_t next = 0;
      a.field("next slot", next);
      // Between steps a session may be stored before its first decision.
      const std::int64_t first = restored_phase_ == Phase::kBetweenSteps ? 0 : 1;
      if (next < first) a.fail(fmt::format("the next slot {} is before slot {}", next, first));
      a.field("round stats", stats_);
      world::Feedback f = edge_.last_feedback();
      a.field("feedback", f.channel_gain, k);
      a.field("feedback", f.rate_bias_fraction, k);
      a.field("feedback", f.cpu_bias_fraction, k);
      a.field("last decision", decision);
      has_decision_ = next > 0;
      if (has_decision_ &&
          (!last_decision_.ParseFromString(decision) || last_decision_.slot() != next - 1)) {
        a.fail("the last decision is not the previous slot's");
      }
      edge_.set_last_feedback(f);
      next_slot_ = next;
    });
    in.read(env::DtecEnv::kSection, env::DtecEnv::kStateVersion,
            [&](bin::ArchiveReader& a) { env::EdgeState::visit_state(a, edge_); });
    in.read(env::DtecEnv::kTwinSection, twin::DigitalTwin::kStateVersion,
            [&](bin::ArchiveReader& a) { edge_.twin().load_state(a); });
    experiment::read_policy_section(
        in, experiment::policy_identity(*policy_, config_, policy_options()),
        *policy_);
    in.expect_all_read("a served session's checkpoint");
    const std::int64_t edge_slot =
        restored_phase_ == Phase::kAwaitingReport ? next_slot_ - 1 : next_slot_;
    if (edge_.slot() != edge_slot) {
      in.fail(env::DtecEnv::kSection,
              fmt::format("the DTEC is at slot {}, the session's section says slot {}",
                          edge_.slot(), edge_slot));
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw InputError(fmt::format("{}: {}", name, e.what()));
  }
  started_ = true;
  durable_slot_ = restored_phase_ == Phase::kAwaitingReport ? next_slot_ : next_slot_ + 1;
}

}  // namespace dtec::serve
