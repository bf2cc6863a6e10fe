// transport_bench: request round-trip latency (p50/p99) and throughput of RpcClient/RpcServer over
// SHM and UDP, for 1 and 100 requests per batch, with the server's handler on its thread pool and,
// for single requests, on the DDS thread (Dispatch::kInline). Spawns its own server process
// (itself, --serve).
// --security adds the same measurements with DDS Security on (a keystore made by
// deploy/security/make-ca.sh in a temporary folder: the server as a worker, the client as a
// coordinator), one after the other in the same run.
//   transport_bench [--rounds N] [--domain D] [--modes M...] [--security]
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <vector>

#include "asymov/transport/rpc_client.h"
#include "child_process.h"
#include "peer_server.h"

using namespace asymov;
using namespace asymov::transport;

namespace {

struct Figures {
  double p50_us = 0;
  double p99_us = 0;
  double requests_per_s = 0;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  auto index = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  return v[index];
}

// Round trip of a batch of `batch` echo requests (all sent in one sample), `rounds` times.
StatusOr<Figures> measure(RpcClient& client, int batch, int rounds, const char* method = "echo") {
  std::vector<double> round_trips;
  Bytes payload(32, 7);
  auto start = Clock::now();
  for (int r = 0; r < rounds; ++r) {
    auto t0 = Clock::now();
    std::vector<std::future<RpcReply>> futures;
    futures.reserve(static_cast<std::size_t>(batch));
    for (int i = 0; i < batch; ++i)
      futures.push_back(client.call(method, payload, Deadline::in(std::chrono::seconds(10))));
    client.flush();
    for (auto& f : futures) {
      RpcReply reply = f.get();
      if (!reply.status.isOk()) return reply.status;
    }
    round_trips.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return Figures{percentile(round_trips, 0.5), percentile(round_trips, 0.99),
                 static_cast<double>(batch) * rounds / seconds};
}

}  // namespace

int main(int argc, char** argv) {
  testing::blockTerminationSignals();
  CLI::App app("asymov transport micro-benchmark");
  bool serve = false;
  std::string serve_id;
  std::string transport = "shm-only";
  std::uint32_t domain = 200 + static_cast<std::uint32_t>(::getpid() % 30);
  int rounds = 2000;
  app.add_flag("--serve", serve, "internal: run as the benchmark's server process");
  app.add_option("--id", serve_id, "internal: server id");
  app.add_option("--transport", transport, "internal: server transport");
  app.add_option("--domain", domain, "DDS domain id (default 200 + pid % 30)");
  app.add_option("--rounds", rounds, "round trips per measurement (batch 100 uses rounds / 20)");
  // shm+udp is the default mode; between processes of one host its data goes over shared memory.
  std::vector<std::string> modes{"shm+udp", "udp-only", "shm-only"};
  app.add_option("--modes", modes, "transports to measure (shm+udp udp-only shm-only)");
  bool secure = false;
  std::string enclave;
  app.add_flag("--security", secure, "also measure with DDS Security on (needs openssl)");
  app.add_option("--enclave", enclave, "internal: the server's DDS Security enclave");
  CLI11_PARSE(app, argc, argv);

  if (serve) {
    TransportOptions options;
    options.domain_id = domain;
    options.mode = *parseTransportMode(transport);
    options.security_enclave = enclave;
    return testing::runPeerServer(options, testing::PeerServerConfig{serve_id, "", 2, 0});
  }

  std::string keystore;
  if (secure) {
    keystore = "/tmp/transport_bench_keystore_" + std::to_string(::getpid());
    const std::string make = std::string(MAKE_CA) + " " + keystore + " ";
    const std::string commands = make + "init && " + make +
                                 "identity server roadmap-worker --id 'bench-*' && " + make +
                                 "identity client coordinator --id 'bench-client*'";
    if (std::system(("(" + commands + ") > /dev/null").c_str()) != 0) {
      std::fprintf(stderr, "cannot make the keystore: %s\n", commands.c_str());
      return 1;
    }
  }
  std::printf("%-9s %-8s %-8s %-6s %10s %10s %12s\n", "transport", "security", "dispatch", "batch", "p50_us",
              "p99_us", "requests/s");
  int exit_code = 0;
  std::vector<std::pair<std::string, bool>> runs;
  for (const std::string& mode : modes) {
    runs.emplace_back(mode, false);
    if (secure) runs.emplace_back(mode, true);
  }
  for (const auto& [mode, with_security] : runs) {
    std::string id = "bench-" + std::to_string(::getpid()) + "-" + mode + (with_security ? "-sec" : "");
    std::replace(id.begin(), id.end(), '+', '_');
    std::string log = "/tmp/transport_bench_server_" + std::to_string(::getpid()) + ".log";
    std::vector<std::string> server_args{
        "--serve", "--id", id, "--transport", mode, "--domain", std::to_string(domain)};
    if (with_security) server_args.insert(server_args.end(), {"--enclave", keystore + "/enclaves/server"});
    testing::ChildProcess server("/proc/self/exe", server_args, log);
    if (!server.waitForLog("READY", std::chrono::seconds(20))) {
      std::fprintf(stderr, "server did not start: %s\n", server.log().c_str());
      return 1;
    }
    TransportOptions options;
    options.domain_id = domain;
    options.mode = *parseTransportMode(mode);
    if (with_security) options.security_enclave = keystore + "/enclaves/client";
    auto participant = ParticipantFactory::create(options, "bench-client");
    if (!participant.isOk()) {
      std::fprintf(stderr, "%s\n", participant.status().toString().c_str());
      return 1;
    }
    RpcClientOptions client_options;
    client_options.server_id = id;
    client_options.flush_delay = std::chrono::seconds(1);  // flush() or the size limit sends
    client_options.max_batch_requests = 100;
    auto client = RpcClient::create(*participant, client_options);
    if (!client.isOk() || !(*client)->waitForServer(Deadline::in(std::chrono::seconds(20))).isOk()) {
      std::fprintf(stderr, "cannot reach the benchmark server over %s\n", mode.c_str());
      return 1;
    }
    // Single requests are sent at once (flush_delay 0); batches of 100 by the size limit.
    client_options.flush_delay = std::chrono::microseconds(0);
    auto single = RpcClient::create(*participant, client_options);
    if (!single.isOk() || !(*single)->waitForServer(Deadline::in(std::chrono::seconds(20))).isOk()) {
      std::fprintf(stderr, "cannot reach the benchmark server over %s\n", mode.c_str());
      return 1;
    }
    (void)measure(**single, 1, 200);  // warm-up
    struct Run {
      const char* dispatch;
      const char* method;
      int batch;
    };
    for (const Run& run :
         {Run{"pool", "echo", 1}, Run{"inline", "echo_inline", 1}, Run{"pool", "echo", 100}}) {
      auto figures = run.batch == 1 ? measure(**single, 1, rounds, run.method)
                                    : measure(**client, run.batch, std::max(1, rounds / 20), run.method);
      if (!figures.isOk()) {
        std::fprintf(stderr, "%s batch %d: %s\n", mode.c_str(), run.batch,
                     figures.status().toString().c_str());
        exit_code = 1;
        continue;
      }
      std::printf("%-9s %-8s %-8s %-6d %10.1f %10.1f %12.0f\n", mode.c_str(), with_security ? "on" : "off",
                  run.dispatch, run.batch, figures->p50_us, figures->p99_us, figures->requests_per_s);
      std::fflush(stdout);
    }
    ::unlink(log.c_str());
  }
  if (!keystore.empty() && std::system(("rm -rf " + keystore).c_str()) != 0) {
    std::fprintf(stderr, "cannot remove %s\n", keystore.c_str());
  }
  return exit_code;
}
