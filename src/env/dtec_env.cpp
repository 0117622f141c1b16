#include "dtec/env/dtec_env.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "dtec/util/archive.hpp"
#include "dtec/util/sections.hpp"

namespace dtec::env {

DtecEnv::DtecEnv(const Config& config, std::shared_ptr<const gaze::AttentionTrace> trace)
    : attention_(std::move(trace)),
      edge_(config, attention_->slots),
      world_(edge_.params(), config.world, attention_, 0),
      allocation_(config.system.users),
      physical_(config.system.users),
      reports_(static_cast<std::size_t>(config.system.users) *
                   static_cast<std::size_t>(config.system.slots_per_round),
               gaze::TileCounts{0, 0, 0}) {}

std::span<const float> DtecEnv::reset(std::uint64_t seed) {
  world_.reset(seed);
  world_.begin_slot(0);
  edge_.twin().round_reports(0, *attention_, reports_);
  edge_.reset(reports_);
  return edge_.observation();
}

StepResult DtecEnv::step(std::span<const float> action) {
  map_action(action, allocation_);
  return step_allocation(allocation_);
}

StepResult DtecEnv::step_allocation(const model::Allocation& a) {
  if (slot() >= world_.slots_available()) {
    throw std::out_of_range("DtecEnv::step: the attention trace has no slot " +
                            std::to_string(slot()));
  }
  // Execute in the DT environment (learning signal) and in the physical world.
  edge_.predict(a);
  world_.execute(a, physical_);
  edge_.record(physical_, world_.feedback());
  if (slot() < world_.slots_available()) begin_slot();  // else the run is over: no next state

  StepResult r;
  r.state = edge_.observation();
  r.reward = edge_.info().twin_reward;
  r.truncated = slot() % params().config.slots_per_round == 0;
  r.info = &edge_.info();
  return r;
}

void DtecEnv::begin_slot() {
  world_.begin_slot(slot());
  if (edge_.round_starts()) edge_.twin().round_reports(round(), *attention_, reports_);
  edge_.begin_slot(reports_);
}

void DtecEnv::save(bin::SectionWriter& out) const {
  out.add(kSection, kStateVersion, [&](bin::ArchiveWriter& a) { EdgeState::visit_state(a, edge_); });
  out.add(kWorldSection, world::PhysicalWorld::kStateVersion,
          [&](bin::ArchiveWriter& a) { world_.save_state(a); });
  out.add(kTwinSection, twin::DigitalTwin::kStateVersion,
          [&](bin::ArchiveWriter& a) { edge_.twin().save_state(a); });
}

void DtecEnv::load(bin::SectionReader& in) {
  in.read(kSection, kStateVersion, [&](bin::ArchiveReader& a) { EdgeState::visit_state(a, edge_); });
  in.read(kWorldSection, world::PhysicalWorld::kStateVersion,
          [&](bin::ArchiveReader& a) { world_.load_state(a); });
  in.read(kTwinSection, twin::DigitalTwin::kStateVersion,
          [&](bin::ArchiveReader& a) { edge_.twin().load_state(a); });
  edge_.set_last_feedback(world_.feedback());
  // Each section is consistent in itself; these tie them together.
  // begin_slot() draws slot t's world and round unless the run is over
  // (slot = slots_available), when they stay at the last slot's.
  const int drawn = std::min(slot(), world_.slots_available() - 1);
  if (world_.slot() != drawn) {
    in.fail(kWorldSection, "the world is at slot " + std::to_string(world_.slot()) +
                               ", the environment's section says slot " + std::to_string(slot()));
  }
  const int per_round = params().config.slots_per_round;
  if (edge_.twin().round_first_slot() != drawn / per_round * per_round) {
    in.fail(kTwinSection, "the twin's round starts at slot " +
                              std::to_string(edge_.twin().round_first_slot()) +
                              ", which does not hold the environment's slot " +
                              std::to_string(slot()));
  }
}

}  // namespace dtec::env
