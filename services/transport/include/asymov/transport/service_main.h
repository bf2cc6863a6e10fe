// serviceMain: the start-up and shutdown every asymov DDS process shares (the task worker, the
// roadmap worker, the coordinator): block SIGTERM/SIGINT before any thread starts, parse the
// service's flags plus the transport flags, create the participant, start the service, print
// "READY <id>" on stdout, wait for a termination signal (restarting the participant and service
// after a long pause when asked), stop the service, exit 0. Optionally it
// refuses an id that another live process already announces.
// Exit codes: 0 after a signal, 30 on bad flags (or a start-up INVALID_ARGUMENT), 40 when DDS or the
// service cannot be set up.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "asymov/core/status.h"

namespace CLI {
class App;
}

namespace asymov::transport {

class Participant;

// A started service: `describe` gives the line printed after READY and at shutdown (e.g. "3
// roadmaps"); destroying the object stops the service.
struct RunningService {
  std::shared_ptr<void> handle;
  std::function<std::string()> describe;
};

struct ServiceMainSpec {
  std::string program;      // "asymov-task-worker"
  std::string description;  // one line for --help
  std::string id_prefix;    // default id is "<prefix>-<pid>"
  // Adds the service's own flags (the transport flags and --id are added by serviceMain).
  std::function<void(CLI::App&)> add_flags;
  // Starts the service on the participant under `id`.
  std::function<StatusOr<RunningService>(const std::shared_ptr<Participant>&, const std::string& id)> start;
  // When > 0: before starting, watch worker presence this long and refuse (exit 30) an id another
  // live process already announces (two servers on one id would both answer every request).
  std::chrono::milliseconds duplicate_id_wait{0};
  // When > 0: a process found paused longer than this (SIGSTOP, a debugger, a frozen VM: longer
  // than the participant lease, so every peer has dropped it) stops its service, makes a new
  // participant and starts the service again, instead of going on with DDS state its peers forgot.
  std::chrono::milliseconds restart_after_pause{0};
  // When > 0: the same after a stop ended by SIGCONT (SIGSTOP, kill -STOP, a job-control stop)
  // longer than this; a stop is known for one, so the bound can be tighter than a pause's (a gap
  // without SIGCONT may be a starved scheduler).
  std::chrono::milliseconds restart_after_stop{0};
};

int serviceMain(int argc, char** argv, const ServiceMainSpec& spec);

}  // namespace asymov::transport
