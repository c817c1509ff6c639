#pragma once
// --realtime: SCHED_FIFO for the control thread and mlockall, so that neither the scheduler
// nor a page fault delays a tick. Either may be refused (no CAP_SYS_NICE, RLIMIT_MEMLOCK);
// the program then runs on with one warning line per refusal rather than not at all.

#include <string>

namespace teleop::onboard {

struct RealtimeResult {
  bool fifo = false;     ///< SCHED_FIFO granted
  bool locked = false;   ///< mlockall granted
  std::string warnings;  ///< one line per refusal (empty when both were granted)
};

/// Locks memory (current and future) and sets SCHED_FIFO at `priority` (1..99).
RealtimeResult enable_realtime(int priority);

}  // namespace teleop::onboard
