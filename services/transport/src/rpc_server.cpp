// RpcServer: dispatches request batches to handlers on a thread pool and coalesces their replies.
#include "asymov/transport/rpc_server.h"

#include <asymov/idl/envelopePubSubTypes.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <exception>
#include <map>
#include <set>
#include <shared_mutex>

#include "asymov/transport/presence.h"
#include "asymov/transport/publisher.h"
#include "asymov/transport/rpc_client.h"
#include "asymov/transport/subscriber.h"
#include "internal/thread_pool.h"

namespace asymov::transport {

struct RpcServer::Impl {
  using CallKey = std::pair<std::string, std::uint64_t>;  // (client id, correlation id)

  std::shared_ptr<Participant> participant;
  RpcServerOptions options;
  std::unique_ptr<Subscriber<envelope::RequestBatchPubSubType>> request_reader;
  std::unique_ptr<Subscriber<envelope::CancelRequestPubSubType>> cancel_reader;
  std::unique_ptr<Publisher<envelope::ReplyBatchPubSubType>> reply_writer;
  std::unique_ptr<PresenceAnnouncer> announcer;
  std::unique_ptr<internal::ThreadPool> pool;

  mutable std::shared_mutex handlers_mutex;
  std::map<std::string, RpcHandler> handlers;

  std::mutex tokens_mutex;
  std::map<CallKey, CancelToken> tokens;

  std::mutex out_mutex;
  std::map<std::string, std::vector<envelope::Reply>> outbox;
  bool writing = false;

  std::mutex refused_mutex;
  std::set<std::string> refused_clients;

  std::atomic<std::uint64_t> requests{0};
  std::atomic<std::uint64_t> cancel_requests{0};
  std::atomic<std::uint64_t> refused{0};

  // Queues a reply; whoever finds no write in progress writes everything queued, one sample per client.
  void enqueueReply(const std::string& client_id, envelope::Reply reply) {
    {
      std::lock_guard lock(out_mutex);
      outbox[client_id].push_back(std::move(reply));
      if (writing) return;
      writing = true;
    }
    while (true) {
      std::map<std::string, std::vector<envelope::Reply>> take;
      {
        std::lock_guard lock(out_mutex);
        if (outbox.empty()) {
          writing = false;
          return;
        }
        take.swap(outbox);
      }
      for (auto& [client, replies] : take) {
        envelope::ReplyBatch batch;
        batch.protocol_version(options.protocol_version);
        batch.client_id(client);
        batch.server_id(options.server_id);
        batch.replies(std::move(replies));
        if (Status s = reply_writer->write(batch); !s.isOk()) {
          spdlog::error("rpc server '{}': cannot reply to client '{}': {}", options.server_id, client,
                        s.message());
        }
      }
    }
  }

  envelope::Reply makeReply(std::uint64_t id, const Status& status, Bytes payload = {}) {
    envelope::Reply reply;
    reply.correlation_id(id);
    Status with_source = status;
    if (!status.isOk() && status.source().empty()) {
      with_source = Status(status.code(), status.message(), options.server_id);
    }
    reply.status(statusToWire(with_source));
    reply.payload(std::move(payload));
    return reply;
  }

  void run(const std::string& client_id, envelope::Request& request, const Deadline& deadline) {
    RequestContext context{client_id, request.method(), request.correlation_id(), deadline};
    Status status;
    Bytes payload;
    if (deadline.cancelled()) {
      status = cancelled("cancelled before it started");
    } else if (deadline.expired()) {
      status = deadlineExceeded("deadline passed before the request started on '" + options.server_id + "'");
    } else {
      RpcHandler handler;
      {
        std::shared_lock lock(handlers_mutex);
        if (auto it = handlers.find(request.method()); it != handlers.end()) handler = it->second;
      }
      if (!handler) {
        status = Status(StatusCode::kUnimplemented, "no handler for method '" + request.method() +
                                                        "' on server '" + options.server_id + "'");
      } else {
        try {
          auto result = handler(context, request.payload());
          if (result.isOk()) {
            payload = std::move(*result);
          } else {
            status = result.status();
          }
        } catch (const std::exception& e) {
          status = internalError("handler of '" + request.method() + "' threw: " + e.what());
        } catch (...) {
          status = internalError("handler of '" + request.method() + "' threw a non-standard exception");
        }
      }
    }
    {
      std::lock_guard lock(tokens_mutex);
      tokens.erase({client_id, request.correlation_id()});
    }
    enqueueReply(client_id, makeReply(request.correlation_id(), status, std::move(payload)));
  }

  void onRequests(envelope::RequestBatch&& batch) {
    if (batch.server_id() != options.server_id) return;  // not for us (shared topic misuse)
    requests.fetch_add(batch.requests().size());
    if (batch.protocol_version() != options.protocol_version) {
      refused.fetch_add(batch.requests().size());
      {
        std::lock_guard lock(refused_mutex);
        if (refused_clients.insert(batch.client_id()).second) {
          spdlog::error(
              "rpc server '{}': refusing requests of client '{}': protocol version {}, this server speaks {}",
              options.server_id, batch.client_id(), batch.protocol_version(), options.protocol_version);
        }
      }
      Status status(StatusCode::kFailedPrecondition,
                    "protocol version mismatch: client speaks " + std::to_string(batch.protocol_version()) +
                        ", server '" + options.server_id + "' speaks " +
                        std::to_string(options.protocol_version),
                    options.server_id);
      for (const auto& r : batch.requests())
        enqueueReply(batch.client_id(), makeReply(r.correlation_id(), status));
      return;
    }
    auto client = std::make_shared<std::string>(batch.client_id());
    for (auto& request : batch.requests()) {
      CancelToken token;
      {
        std::lock_guard lock(tokens_mutex);
        tokens[{*client, request.correlation_id()}] = token;
      }
      Deadline deadline = deadlineFromWireNs(request.deadline_ns(), token);
      auto shared = std::make_shared<envelope::Request>(std::move(request));
      bool queued = pool->submit([this, client, shared, deadline] { run(*client, *shared, deadline); });
      if (!queued) {
        enqueueReply(*client, makeReply(shared->correlation_id(), unavailable("server shutting down")));
      }
    }
  }

  void onCancel(envelope::CancelRequest&& cancel) {
    std::lock_guard lock(tokens_mutex);
    for (auto id : cancel.correlation_ids()) {
      if (auto it = tokens.find({cancel.client_id(), id}); it != tokens.end()) {
        it->second.cancel();
        cancel_requests.fetch_add(1);
      }
    }
  }
};

RpcServer::RpcServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

StatusOr<std::unique_ptr<RpcServer>> RpcServer::create(std::shared_ptr<Participant> participant,
                                                       RpcServerOptions options) {
  if (options.server_id.empty()) return invalidArgument("rpc server: server id must not be empty");
  for (char c : options.server_id) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) {
      return invalidArgument("rpc server: server id '" + options.server_id +
                             "' must use only letters, digits, '-', '_' and '.'");
    }
  }
  if (options.protocol_version == 0) options.protocol_version = protocolVersion();
  if (options.worker_threads == 0) options.worker_threads = 1;
  if (options.capacity == 0) options.capacity = static_cast<std::uint32_t>(options.worker_threads);

  auto impl = std::make_unique<Impl>();
  Impl* raw = impl.get();
  impl->participant = participant;
  impl->options = options;
  impl->pool = std::make_unique<internal::ThreadPool>(options.worker_threads);
  auto writer = Publisher<envelope::ReplyBatchPubSubType>::create(
      participant, rpcReplyTopic(options.server_id), kRpcWriterProfile);
  if (!writer.isOk()) return writer.status();
  impl->reply_writer = std::move(*writer);

  Subscriber<envelope::CancelRequestPubSubType>::Callbacks cancel_callbacks;
  cancel_callbacks.on_sample = [raw](envelope::CancelRequest&& c, const fdds::SampleInfo&) {
    raw->onCancel(std::move(c));
  };
  auto cancel = Subscriber<envelope::CancelRequestPubSubType>::create(
      participant, rpcCancelTopic(options.server_id), kRpcReaderProfile, std::move(cancel_callbacks));
  if (!cancel.isOk()) return cancel.status();
  impl->cancel_reader = std::move(*cancel);

  Subscriber<envelope::RequestBatchPubSubType>::Callbacks request_callbacks;
  request_callbacks.on_sample = [raw](envelope::RequestBatch&& b, const fdds::SampleInfo&) {
    raw->onRequests(std::move(b));
  };
  auto reader = Subscriber<envelope::RequestBatchPubSubType>::create(
      participant, rpcRequestTopic(options.server_id), kRpcReaderProfile, std::move(request_callbacks));
  if (!reader.isOk()) return reader.status();
  impl->request_reader = std::move(*reader);

  if (!options.role.empty()) {
    char host[64] = {};
    ::gethostname(host, sizeof(host) - 1);
    WorkerInfo info{options.server_id,        options.role, options.capacity,
                    options.protocol_version, host,         ::getpid()};
    auto announcer = PresenceAnnouncer::create(participant, info);
    if (!announcer.isOk()) return announcer.status();
    impl->announcer = std::move(*announcer);
  }
  return std::unique_ptr<RpcServer>(new RpcServer(std::move(impl)));
}

RpcServer::~RpcServer() {
  impl_->announcer.reset();
  impl_->request_reader.reset();  // no new work
  impl_->cancel_reader.reset();
  {
    std::lock_guard lock(impl_->tokens_mutex);
    for (auto& [key, token] : impl_->tokens) token.cancel();
  }
  impl_->pool->shutdown();  // queued requests finish quickly as CANCELLED
  impl_->reply_writer.reset();
}

void RpcServer::registerHandler(const std::string& method, RpcHandler handler) {
  std::unique_lock lock(impl_->handlers_mutex);
  impl_->handlers[method] = std::move(handler);
}

RpcServerStats RpcServer::stats() const {
  return RpcServerStats{impl_->requests.load(), impl_->cancel_requests.load(), impl_->refused.load()};
}

const std::string& RpcServer::serverId() const { return impl_->options.server_id; }

}  // namespace asymov::transport
