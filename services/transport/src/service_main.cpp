// serviceMain: shared start-up / shutdown of the asymov DDS processes.
#include "asymov/transport/service_main.h"

#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <optional>
#include <thread>

#include "asymov/core/exit_codes.h"
#include "asymov/core/version.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/presence.h"
#include "asymov/transport/security.h"
#include "asymov/transport/transport_options.h"
#include "systemd_notify.h"

namespace asymov::transport {
namespace {

// The main thread wakes this often to see whether the process was paused (a longer gap).
constexpr std::chrono::milliseconds kPauseTick{200};

// Another live process announcing `id` (a process of this host whose pid no longer runs is a stale
// announcement of a crashed predecessor, not a duplicate). Watches presence for `wait`.
StatusOr<std::optional<WorkerInfo>> findDuplicate(const std::shared_ptr<Participant>& participant,
                                                  const std::string& id, std::chrono::milliseconds wait) {
  auto monitor = PresenceMonitor::create(participant);
  if (!monitor.isOk()) return monitor.status();
  char host[64] = {};
  ::gethostname(host, sizeof(host) - 1);
  const auto until = Clock::now() + wait;
  do {
    if (auto info = (*monitor)->worker(id)) {
      const bool same_host = info->host == host;
      const bool stale =
          same_host && info->pid > 0 && ::kill(static_cast<pid_t>(info->pid), 0) != 0 && errno == ESRCH;
      if (!(same_host && info->pid == ::getpid()) && !stale) return std::optional<WorkerInfo>(*info);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } while (Clock::now() < until);
  return std::optional<WorkerInfo>();
}

}  // namespace

int serviceMain(int argc, char** argv, const ServiceMainSpec& spec) {
  // A closed stdout/stderr (a log pipe whose reader died) must not kill the service: writes fail.
  signal(SIGPIPE, SIG_IGN);
  // Block the termination signals before any thread starts, so that only sigwait sees them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  // SIGCONT too: a blocked SIGCONT still resumes a stopped process, and stays pending to tell the
  // main loop that the gap it sees was a stop (SIGSTOP, kill -STOP), not a slow scheduler.
  sigset_t continued_signal;
  sigemptyset(&continued_signal);
  sigaddset(&continued_signal, SIGCONT);
  pthread_sigmask(SIG_BLOCK, &continued_signal, nullptr);

  CLI::App app{spec.program + ": " + spec.description};
  app.set_version_flag("--version", spec.program + " " + kVersion);
  std::string id = spec.id_prefix + "-" + std::to_string(::getpid());
  app.add_option("--id", id, "id clients address (default " + spec.id_prefix + "-<pid>)");
  if (spec.add_flags) spec.add_flags(app);
  TransportFlagValues flags;
  addTransportFlags(app, flags);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : kExitInputError;
  }
  auto options = resolveTransportOptions(flags);
  if (!options.isOk()) {
    std::fprintf(stderr, "%s: %s\n", spec.program.c_str(), options.status().toString().c_str());
    return kExitInputError;
  }
  auto participant = ParticipantFactory::create(*options, spec.program + "-" + id);
  if (!participant.isOk()) {
    std::fprintf(stderr, "%s: %s\n", spec.program.c_str(), participant.status().toString().c_str());
    return joinFailureExitCode(participant.status());
  }
  if (options->mode == TransportMode::kDiscoveryClient ||
      options->mode == TransportMode::kDiscoveryClientUdp) {
    // A discovery client is of no use before it reaches its server: say so, keep trying, and say
    // READY only once the server answered (SIGTERM/SIGINT still stop the wait).
    const std::string server =
        options->discovery_server.empty() ? "from the profile" : options->discovery_server;
    auto next_note = Clock::now();
    while (!(*participant)->waitForDiscovery(Deadline::in(std::chrono::milliseconds(500)))) {
      if (Clock::now() >= next_note) {
        std::fprintf(stderr, "%s %s: discovery server %s not reachable yet; retrying (not ready)\n",
                     spec.program.c_str(), id.c_str(), server.c_str());
        next_note = Clock::now() + std::chrono::seconds(5);
      }
      const timespec poll{0, 0};
      if (const int sig = sigtimedwait(&signals, nullptr, &poll); sig > 0) {
        std::fprintf(stderr, "%s %s: signal %d before the discovery server answered, stopping\n",
                     spec.program.c_str(), id.c_str(), sig);
        return kExitSolved;
      }
    }
  }
  if (spec.duplicate_id_wait.count() > 0) {
    auto duplicate = findDuplicate(*participant, id, spec.duplicate_id_wait);
    if (!duplicate.isOk()) {
      std::fprintf(stderr, "%s: %s\n", spec.program.c_str(), duplicate.status().toString().c_str());
      return kExitUnavailable;
    }
    if (*duplicate) {
      const auto& d = **duplicate;
      std::fprintf(stderr,
                   "%s: error: id '%s' is already used on domain %u by a %s (pid %lld on host %s); give this "
                   "process another --id\n",
                   spec.program.c_str(), id.c_str(), options->domain_id, d.role.c_str(),
                   static_cast<long long>(d.pid), d.host.c_str());
      return kExitInputError;
    }
  }
  auto service = spec.start(*participant, id);
  if (!service.isOk()) {
    std::fprintf(stderr, "%s: %s\n", spec.program.c_str(), service.status().toString().c_str());
    return joinFailureExitCode(service.status());
  }
  const std::string what = service->describe ? service->describe() : std::string();
  std::printf("READY %s (domain %u, %s%s%s)\n", id.c_str(), options->domain_id,
              std::string(transportModeName(options->mode)).c_str(), what.empty() ? "" : ", ", what.c_str());
  std::fflush(stdout);
  // Type=notify units: ready now; the watchdog (WatchdogSec=) is fed while DDS round trips work.
  sdNotify("READY=1\nSTATUS=" + id + " ready (" + std::string(transportModeName(options->mode)) + ")");
  auto watchdog = ServiceWatchdog::start(*participant, id);
  int sig = 0;
  auto last_tick = Clock::now();
  while (sig <= 0) {
    const timespec tick{0, kPauseTick.count() * 1000000L};
    sig = sigtimedwait(&signals, nullptr, &tick);
    const auto now = Clock::now();
    const auto gap = std::chrono::duration_cast<std::chrono::milliseconds>(now - last_tick);
    last_tick = now;
    const timespec no_wait{0, 0};
    const bool stopped = sigtimedwait(&continued_signal, nullptr, &no_wait) == SIGCONT;
    const bool long_pause = spec.restart_after_pause.count() > 0 && gap >= spec.restart_after_pause;
    const bool long_stop = stopped && spec.restart_after_stop.count() > 0 && gap >= spec.restart_after_stop;
    if (sig > 0 || !(long_pause || long_stop)) continue;
    // Stopped (SIGSTOP, a debugger, a frozen VM) longer than the participant lease: every peer has
    // dropped this process, and a shared-memory port a peer found unresponsive meanwhile may have
    // been replaced, leaving this participant deaf. Start afresh: a new participant, the service
    // started again (what it persisted is reloaded), so that peers discover it as new.
    std::fprintf(stderr,
                 "%s %s: resumed after a %s of %lld ms (more than %lld ms): restarting its DDS "
                 "participant and service\n",
                 spec.program.c_str(), id.c_str(), stopped ? "stop" : "pause",
                 static_cast<long long>(gap.count()),
                 static_cast<long long>(long_pause ? spec.restart_after_pause.count()
                                                   : spec.restart_after_stop.count()));
    watchdog.reset();
    service->handle.reset();
    participant->reset();  // the last owner: the old participant is deleted here
    auto fresh = ParticipantFactory::create(*options, spec.program + "-" + id);
    if (!fresh.isOk()) {
      std::fprintf(stderr, "%s: after the pause: %s\n", spec.program.c_str(),
                   fresh.status().toString().c_str());
      return kExitUnavailable;
    }
    *participant = std::move(*fresh);
    service = spec.start(*participant, id);
    if (!service.isOk()) {
      std::fprintf(stderr, "%s: after the pause: %s\n", spec.program.c_str(),
                   service.status().toString().c_str());
      return kExitUnavailable;
    }
    std::fprintf(stderr, "%s %s: serving again after the pause\n", spec.program.c_str(), id.c_str());
    watchdog = ServiceWatchdog::start(*participant, id);
    last_tick = Clock::now();
  }
  sdNotify("STOPPING=1");
  watchdog.reset();
  std::fprintf(stderr, "%s %s: signal %d%s%s, stopping\n", spec.program.c_str(), id.c_str(), sig,
               service->describe ? ", " : "", service->describe ? service->describe().c_str() : "");
  service->handle.reset();
  return kExitSolved;
}

}  // namespace asymov::transport
