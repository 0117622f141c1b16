#pragma once
/// Background work that must not delay a decision: the server's checkpoint
/// writer. (Not a learner's training thread: a decision at a round's end
/// waits for its update in progress, and a low priority made that wait
/// long on a busy core.)

namespace dtec::util {

/// Nice 19 for the calling thread only (Linux schedules each thread as a
/// task of its own): a thread woken for a decision gets the core first,
/// while this one still gets a share on a busy core (SCHED_IDLE would get
/// none: a saturated server would never checkpoint). Best effort: where it
/// fails, only latency suffers.
void lower_this_threads_priority() noexcept;

}  // namespace dtec::util
