// systemd service notification without libsystemd: the sd_notify datagram protocol ($NOTIFY_SOCKET)
// for Type=notify units (READY=1, STOPPING=1, STATUS=...) and the watchdog (WatchdogSec=,
// $WATCHDOG_USEC). The watchdog is fed only while a DDS round trip through the process's own
// participant completes: a sample written on a private topic must come back before the next feed,
// so a participant that hangs stops the feeding and systemd restarts the service.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "asymov/transport/participant.h"

namespace asymov::transport {

// Sends `state` ("READY=1", ...) to $NOTIFY_SOCKET; false when it is unset or the send fails.
bool sdNotify(std::string_view state);

class ServiceWatchdog {
 public:
  // nullptr when $WATCHDOG_USEC is unset (or $WATCHDOG_PID names another process), or when the
  // loopback topic cannot be created (said on stderr).
  static std::unique_ptr<ServiceWatchdog> start(std::shared_ptr<Participant> participant,
                                                const std::string& id);
  ~ServiceWatchdog();
  ServiceWatchdog(const ServiceWatchdog&) = delete;
  ServiceWatchdog& operator=(const ServiceWatchdog&) = delete;

 private:
  struct Impl;
  explicit ServiceWatchdog(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace asymov::transport
