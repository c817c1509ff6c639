#include "hal/linux/onboard/realtime.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace teleop::onboard {

RealtimeResult enable_realtime(int priority) {
  RealtimeResult r;
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    r.locked = true;
  } else {
    r.warnings.append("warning: mlockall refused (")
        .append(std::strerror(errno))
        .append("): page faults may delay ticks; raise RLIMIT_MEMLOCK (ulimit -l)\n");
  }
  sched_param sp{};
  sp.sched_priority = priority;
  if (::sched_setscheduler(0, SCHED_FIFO, &sp) == 0) {
    r.fifo = true;
  } else {
    r.warnings.append("warning: SCHED_FIFO refused (")
        .append(std::strerror(errno))
        .append("): running at normal priority; needs CAP_SYS_NICE or an rtprio limit\n");
  }
  return r;
}

}  // namespace teleop::onboard
