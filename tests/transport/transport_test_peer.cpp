// transport_test_peer: a real separate process for the multi-process transport tests.
//   transport_test_peer server --id S [--role R] [--threads N] [--protocol-version V] [transport flags]
//   transport_test_peer client --server S [--count N] [transport flags]   (echo N requests, check them)
#include <CLI/CLI.hpp>
#include <cstdio>
#include <vector>

#include "asymov/transport/rpc_client.h"
#include "asymov/transport/transport_options.h"
#include "peer_server.h"

using namespace asymov;
using namespace asymov::transport;

namespace {

int runClient(const TransportOptions& options, const std::string& server_id, int count) {
  auto participant = ParticipantFactory::create(options, "peer-client");
  if (!participant.isOk()) {
    std::fprintf(stderr, "error: %s\n", participant.status().toString().c_str());
    return 2;
  }
  RpcClientOptions client_options;
  client_options.server_id = server_id;
  auto client = RpcClient::create(*participant, client_options);
  if (!client.isOk()) {
    std::fprintf(stderr, "error: %s\n", client.status().toString().c_str());
    return 2;
  }
  if (Status s = (*client)->waitForServer(Deadline::in(std::chrono::seconds(20))); !s.isOk()) {
    std::fprintf(stderr, "error: %s\n", s.toString().c_str());
    return 1;
  }
  std::vector<std::future<RpcReply>> futures;
  for (int i = 0; i < count; ++i) {
    futures.push_back((*client)->call("echo", testing::toBytes("msg-" + std::to_string(i)),
                                      Deadline::in(std::chrono::seconds(20))));
  }
  (*client)->flush();
  for (int i = 0; i < count; ++i) {
    RpcReply reply = futures[static_cast<std::size_t>(i)].get();
    std::string expected = "msg-" + std::to_string(i);
    if (!reply.status.isOk() || testing::toString(reply.payload) != expected) {
      std::fprintf(stderr, "error: reply %d: %s payload '%s'\n", i, reply.status.toString().c_str(),
                   testing::toString(reply.payload).c_str());
      return 1;
    }
  }
  std::printf("OK %d\n", count);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  testing::blockTerminationSignals();
  CLI::App app("asymov transport test peer");
  app.require_subcommand(1);
  app.fallthrough();  // transport flags may follow the subcommand
  TransportFlagValues flags;
  addTransportFlags(app, flags);
  testing::PeerServerConfig server_config;
  auto* server = app.add_subcommand("server", "serve echo/sleep/throw/stats until SIGTERM");
  server->add_option("--id", server_config.id, "worker id")->required();
  server->add_option("--role", server_config.role, "announce presence with this role");
  server->add_option("--threads", server_config.threads, "handler threads");
  server->add_option("--protocol-version", server_config.protocol_version, "override (tests only)");
  std::string server_id;
  int count = 50;
  auto* client = app.add_subcommand("client", "send echo requests and check the replies");
  client->add_option("--server", server_id, "worker id of the server")->required();
  client->add_option("--count", count, "number of requests");
  CLI11_PARSE(app, argc, argv);

  auto options = resolveTransportOptions(flags);
  if (!options.isOk()) {
    std::fprintf(stderr, "error: %s\n", options.status().toString().c_str());
    return 2;
  }
  if (server->parsed()) return testing::runPeerServer(*options, server_config);
  return runClient(*options, server_id, count);
}
