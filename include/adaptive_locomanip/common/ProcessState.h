#pragma once
// The state of a process of this host, from /proc/<pid>/stat: for a fault report (a node killed, or
// stopped by SIGSTOP, or running but silent).
#include <string>

namespace adaptive_locomanip {

enum class ProcessState { Gone, Stopped, Running };

// Gone: no such process, or a zombie (it has exited, not yet reaped); Stopped: 'T' or 't'.
ProcessState processState(int pid);
const char* processStateName(ProcessState s);  // "gone", "stopped", "running"

}  // namespace adaptive_locomanip
