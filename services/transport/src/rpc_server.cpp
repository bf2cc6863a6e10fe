// RpcServer: dispatches request batches to handlers on a thread pool and coalesces their replies.
// A reply is written only once the reply writer has matched the requesting participant's reply
// reader: DDS discovery is not symmetric, and a reply written to a volatile topic before the writer
// knows the reader is never delivered (the client would wait for its deadline). Such replies are
// parked and written when the match arrives. A client whose request writer loses liveliness or
// unmatches (its process died or paused) has its running requests cancelled.
#include "asymov/transport/rpc_server.h"

#include <asymov/idl/envelopePubSubTypes.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <set>
#include <shared_mutex>
#include <thread>

#include "asymov/transport/presence.h"
#include "asymov/transport/publisher.h"
#include "asymov/transport/rpc_client.h"
#include "asymov/transport/subscriber.h"
#include "internal/thread_pool.h"

namespace asymov::transport {

namespace {

using eprosima::fastrtps::rtps::GuidPrefix_t;
// How long a reply waits for its client's reader to be matched before it is dropped.
constexpr auto kParkLimit = std::chrono::seconds(120);

void countMatch(std::map<GuidPrefix_t, int>& counts, const fdds::InstanceHandle_t& handle, int change) {
  const auto prefix = eprosima::fastrtps::rtps::iHandle2GUID(handle).guidPrefix;
  int& n = counts[prefix];
  n += change;
  if (n <= 0) counts.erase(prefix);
}

}  // namespace

struct RpcServer::Impl {
  using CallKey = std::pair<std::string, std::uint64_t>;  // (client id, correlation id)
  struct Parked {
    std::vector<envelope::Reply> replies;
    Clock::time_point since;
    bool reported = false;  // the long wait was logged
  };

  std::shared_ptr<Participant> participant;
  RpcServerOptions options;
  std::unique_ptr<Subscriber<envelope::RequestBatchPubSubType>> request_reader;
  std::unique_ptr<Subscriber<envelope::CancelRequestPubSubType>> cancel_reader;
  std::unique_ptr<Publisher<envelope::ReplyBatchPubSubType>> reply_writer;
  std::unique_ptr<PresenceAnnouncer> announcer;
  std::unique_ptr<internal::ThreadPool> pool;

  struct Registered {
    RpcHandler handler;
    Dispatch dispatch = Dispatch::kPool;
  };
  mutable std::shared_mutex handlers_mutex;
  std::map<std::string, Registered> handlers;

  std::mutex tokens_mutex;
  std::map<CallKey, CancelToken> tokens;

  std::mutex out_mutex;
  std::map<std::string, std::vector<envelope::Reply>> outbox;
  bool writing = false;
  // Under out_mutex: the participant each client's requests came from, the request writers and
  // reply readers matched per remote participant, and the replies waiting for a reader match.
  std::map<std::string, eprosima::fastrtps::rtps::GUID_t> client_writer;
  std::map<GuidPrefix_t, int> request_writers;
  std::map<GuidPrefix_t, int> reply_readers;
  std::map<std::string, Parked> parked;
  // The flusher thread writes parked replies when a match arrives (a handler pool busy with long
  // requests must not hold them back) and drops those parked longer than kParkLimit.
  std::condition_variable match_changed;
  bool match_dirty = false;
  bool stopping = false;
  std::thread flusher;

  std::mutex refused_mutex;
  std::set<std::string> refused_clients;

  std::atomic<std::uint64_t> requests{0};
  std::atomic<std::uint64_t> cancel_requests{0};
  std::atomic<std::uint64_t> refused{0};

  // True when the reply writer has matched the reply reader of every client in `client`'s participant
  // (as many readers as that participant has request writers), or the participant is unknown.
  bool reachableLocked(const std::string& client) const {
    auto it = client_writer.find(client);
    if (it == client_writer.end()) return true;
    auto readers = reply_readers.find(it->second.guidPrefix);
    auto writers = request_writers.find(it->second.guidPrefix);
    const int need = std::max(1, writers == request_writers.end() ? 0 : writers->second);
    return readers != reply_readers.end() && readers->second >= need;
  }

  // Queues a reply; whoever finds no write in progress writes everything queued, one sample per client.
  void enqueueReply(const std::string& client_id, envelope::Reply reply) {
    {
      std::lock_guard lock(out_mutex);
      outbox[client_id].push_back(std::move(reply));
    }
    drain();
  }

  void drain() {
    {
      std::lock_guard lock(out_mutex);
      if (writing) return;
      writing = true;
    }
    while (true) {
      std::map<std::string, std::vector<envelope::Reply>> take;
      {
        std::lock_guard lock(out_mutex);
        for (auto it = outbox.begin(); it != outbox.end();) {
          if (reachableLocked(it->first)) {
            ++it;
            continue;
          }
          auto& p = parked[it->first];
          if (p.replies.empty()) p.since = Clock::now();
          for (auto& r : it->second) p.replies.push_back(std::move(r));
          it = outbox.erase(it);
        }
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

  // Stops the flusher and deletes the DDS entities before the members their callbacks use.
  ~Impl() {
    stopFlusher();
    request_reader.reset();
    cancel_reader.reset();
    reply_writer.reset();
  }
  void stopFlusher() {
    {
      std::lock_guard lock(out_mutex);
      stopping = true;
    }
    match_changed.notify_all();
    if (flusher.joinable()) flusher.join();
  }

  void flushLoop() {
    std::unique_lock lock(out_mutex);
    while (!stopping) {
      match_changed.wait_for(lock, std::chrono::seconds(1), [this] { return stopping || match_dirty; });
      match_dirty = false;
      if (parked.empty()) continue;
      bool any = false;
      const auto now = Clock::now();
      for (auto it = parked.begin(); it != parked.end();) {
        if (reachableLocked(it->first)) {
          auto& out = outbox[it->first];
          for (auto& r : it->second.replies) out.push_back(std::move(r));
          it = parked.erase(it);
          any = true;
        } else if (!it->second.reported && now - it->second.since > std::chrono::seconds(2)) {
          it->second.reported = true;
          const auto w = client_writer.find(it->first);
          const auto prefix = w == client_writer.end() ? GuidPrefix_t() : w->second.guidPrefix;
          spdlog::warn(
              "rpc server '{}': {} replies to client '{}' wait for its reply reader ({} readers, {} request "
              "writers of its participant matched)",
              options.server_id, it->second.replies.size(), it->first,
              reply_readers.count(prefix) ? reply_readers.at(prefix) : 0,
              request_writers.count(prefix) ? request_writers.at(prefix) : 0);
          ++it;
        } else if (now - it->second.since > kParkLimit) {
          spdlog::warn(
              "rpc server '{}': dropped {} replies to client '{}': its reply reader was never matched",
              options.server_id, it->second.replies.size(), it->first);
          it = parked.erase(it);
        } else {
          ++it;
        }
      }
      if (any) {
        lock.unlock();
        drain();
        lock.lock();
      }
    }
  }

  // Called on DDS threads: records the match and wakes the flusher (never writes here).
  void onMatchChange(std::map<GuidPrefix_t, int> Impl::*counts, const fdds::InstanceHandle_t& handle,
                     int change) {
    {
      std::lock_guard lock(out_mutex);
      countMatch(this->*counts, handle, change);
      match_dirty = true;
    }
    match_changed.notify_all();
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
        if (auto it = handlers.find(request.method()); it != handlers.end()) handler = it->second.handler;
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

  Dispatch dispatchOf(const std::string& method) const {
    std::shared_lock lock(handlers_mutex);
    auto it = handlers.find(method);
    return it == handlers.end() ? Dispatch::kPool : it->second.dispatch;
  }

  void onRequests(envelope::RequestBatch&& batch, const fdds::SampleInfo& info) {
    if (batch.server_id() != options.server_id) return;  // not for us (shared topic misuse)
    {
      std::lock_guard lock(out_mutex);
      client_writer[batch.client_id()] = info.sample_identity.writer_guid();
    }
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
      const std::uint64_t id = request.correlation_id();
      const bool acknowledge = request.acknowledge();
      if (acknowledge) {
        // Received: the client stops waiting for an acknowledgement (the answer follows, however long
        // the queue). Written before the answer; parked like any reply until the client's reader is
        // matched.
        envelope::Reply accepted = makeReply(id, Status::ok());
        accepted.accepted(true);
        enqueueReply(*client, std::move(accepted));
      }
      if (dispatchOf(request.method()) == Dispatch::kInline) {
        run(*client, request, deadline);
        continue;
      }
      auto shared = std::make_shared<envelope::Request>(std::move(request));
      bool queued = pool->submit([this, client, shared, deadline] { run(*client, *shared, deadline); });
      if (!queued) enqueueReply(*client, makeReply(id, unavailable("server shutting down")));
    }
  }

  // The request writer `handle` is gone (liveliness lost or unmatched): cancels its clients' calls.
  void onClientGone(const fdds::InstanceHandle_t& handle) {
    const auto guid = eprosima::fastrtps::rtps::iHandle2GUID(handle);
    std::set<std::string> gone;
    {
      std::lock_guard lock(out_mutex);
      for (const auto& [client, writer] : client_writer)
        if (writer == guid) gone.insert(client);
    }
    if (gone.empty()) return;
    std::lock_guard lock(tokens_mutex);
    for (auto& [key, token] : tokens) {
      if (gone.count(key.first) == 0 || token.isCancelled()) continue;
      token.cancel();
      spdlog::warn("rpc server '{}': client '{}' is gone; its request {} is cancelled", options.server_id,
                   key.first, key.second);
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
  impl->flusher = std::thread([raw] { raw->flushLoop(); });
  auto writer = Publisher<envelope::ReplyBatchPubSubType>::create(
      participant, rpcReplyTopic(options.server_id), kRpcWriterProfile,
      [raw](const fdds::PublicationMatchedStatus& m) {
        raw->onMatchChange(&Impl::reply_readers, m.last_subscription_handle, m.current_count_change);
      });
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
  request_callbacks.on_sample = [raw](envelope::RequestBatch&& b, const fdds::SampleInfo& info) {
    raw->onRequests(std::move(b), info);
  };
  request_callbacks.on_matched = [raw](const fdds::SubscriptionMatchedStatus& m) {
    raw->onMatchChange(&Impl::request_writers, m.last_publication_handle, m.current_count_change);
    if (m.current_count_change < 0) raw->onClientGone(m.last_publication_handle);
  };
  request_callbacks.on_liveliness = [raw](const fdds::LivelinessChangedStatus& l) {
    if (l.not_alive_count_change > 0) raw->onClientGone(l.last_publication_handle);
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
  impl_->stopFlusher();     // replies still parked are dropped with the server
  impl_->reply_writer.reset();
}

void RpcServer::registerHandler(const std::string& method, RpcHandler handler, Dispatch dispatch) {
  std::unique_lock lock(impl_->handlers_mutex);
  impl_->handlers[method] = Impl::Registered{std::move(handler), dispatch};
}

Status RpcServer::waitForRepliesAcknowledged(const Deadline& deadline) const {
  const eprosima::fastrtps::Duration_t wait(std::clamp(deadline.secondsLeft(), 0.0, 3600.0));
  if (impl_->reply_writer->writer()->wait_for_acknowledgments(wait) ==
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    return Status::ok();
  return deadlineExceeded("rpc server '" + impl_->options.server_id +
                          "': replies not acknowledged before the deadline");
}

RpcServerStats RpcServer::stats() const {
  return RpcServerStats{impl_->requests.load(), impl_->cancel_requests.load(), impl_->refused.load()};
}

const std::string& RpcServer::serverId() const { return impl_->options.server_id; }

}  // namespace asymov::transport
