#include "dtec/learner/belief_view.hpp"

#include <stdexcept>

#include "dtec/util/archive.hpp"
#include "dtec/util/binary_io.hpp"

namespace dtec::learner {
namespace {

/// The twin estimator a learner's own belief is, with [twin]'s settings.
TwinConfig estimator_config(const TwinConfig& twin, ChannelBelief belief) {
  TwinConfig c = twin;
  switch (belief) {
    case ChannelBelief::kLast: c.channel_estimator = ChannelEstimator::kLast; break;
    case ChannelBelief::kEwma: c.channel_estimator = ChannelEstimator::kEwma; break;
    case ChannelBelief::kFitted: c.channel_estimator = ChannelEstimator::kFitted; break;
    case ChannelBelief::kScored: c.channel_estimator = ChannelEstimator::kScored; break;
    case ChannelBelief::kTwin: throw std::logic_error("BeliefView: the twin's belief is not an estimate");
  }
  return c;
}

}  // namespace

BeliefView::BeliefView(const Config& config, ChannelBelief belief) {
  if (belief != ChannelBelief::kTwin) {
    estimate_.emplace(config.system.users, estimator_config(config.twin, belief));
  }
}

void BeliefView::observe(const policy::DecisionContext& context) {
  if (!estimate_) return;
  const int slot = context.slot();
  if (slot == 0 || slot < next_slot_) {
    estimate_->reset();
    next_slot_ = 0;
  }
  // The feedback of the slot before arrived with this one: recorded once.
  if (slot > next_slot_) estimate_->record(context.last_feedback().channel_gain);
  next_slot_ = slot;
}

void BeliefView::conditions(const policy::DecisionContext& context,
                            model::SlotConditions& out) const {
  if (trusted_) {
    own_conditions(context, out);
  } else {
    context.twin().conditions(context.slot(), out);
  }
}

void BeliefView::own_conditions(const policy::DecisionContext& context,
                                model::SlotConditions& out) const {
  if (!estimate_) throw std::logic_error("BeliefView: the twin's belief has no own view");
  context.twin().conditions(context.slot(), out);
  out.fading = &*estimate_;
  for (int k = 0; k < out.users(); ++k) {
    out.channel_gain[static_cast<std::size_t>(k)] = estimate_->point_gain(k);
  }
}

void BeliefView::save(std::ostream& out) const {
  if (!estimate_) return;
  bin::write<std::int32_t>(out, next_slot_);
  bin::ArchiveWriter archive(out, "learner channel belief");
  estimate_->save_state(archive);
}

void BeliefView::load(std::istream& in) {
  if (!estimate_) return;
  const auto slot = bin::read<std::int32_t>(in, "learner channel belief");
  if (slot < 0) throw std::runtime_error("learner channel belief: a negative slot");
  bin::ArchiveReader archive(in, "learner channel belief");
  estimate_->load_state(archive);
  next_slot_ = slot;
}

}  // namespace dtec::learner
