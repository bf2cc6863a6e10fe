// RpcClient: request batching, correlation, deadlines, cancellation and server-loss detection.
#include "asymov/transport/rpc_client.h"

#include <asymov/idl/envelopePubSubTypes.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <thread>
#include <unordered_map>

#include "asymov/transport/publisher.h"
#include "asymov/transport/subscriber.h"

namespace asymov::transport {

std::string rpcRequestTopic(const std::string& server_id) { return "asymov/rpc/" + server_id + "/request"; }
std::string rpcReplyTopic(const std::string& server_id) { return "asymov/rpc/" + server_id + "/reply"; }
std::string rpcCancelTopic(const std::string& server_id) { return "asymov/rpc/" + server_id + "/cancel"; }

namespace {

constexpr auto kPollPeriod =
    std::chrono::milliseconds(5);  // cancel-token check period while calls are pending
constexpr auto kIdlePeriod = std::chrono::milliseconds(50);  // timer period while nothing is pending

std::string defaultClientId() {
  static std::atomic<int> counter{0};
  char host[64] = {};
  ::gethostname(host, sizeof(host) - 1);
  return std::string(host) + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
}

bool validId(const std::string& id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
}

}  // namespace

struct RpcClient::Impl {
  struct Pending {
    std::promise<RpcReply> promise;
    Deadline deadline;
    // Until the server acknowledges the call; Clock::time_point::max() once it has (or when no
    // acknowledgement is asked).
    Clock::time_point ack_by = Clock::time_point::max();
  };

  std::shared_ptr<Participant> participant;
  RpcClientOptions options;
  std::unique_ptr<Publisher<envelope::RequestBatchPubSubType>> request_writer;
  std::unique_ptr<Publisher<envelope::CancelRequestPubSubType>> cancel_writer;
  std::unique_ptr<Subscriber<envelope::ReplyBatchPubSubType>> reply_reader;

  mutable std::mutex mutex;
  std::condition_variable wake;
  std::unordered_map<std::uint64_t, Pending> pending;
  std::vector<envelope::Request> batch;
  std::size_t batch_bytes = 0;
  Clock::time_point batch_started;
  std::uint64_t next_id = 1;
  // Set when the server's reply writer lost liveliness; cleared when it is alive or matched again.
  // (Availability cannot wait for "alive": a second reader of an already-alive writer is not told.)
  bool liveliness_lost = false;
  Clock::time_point timer_wake_at = Clock::time_point::min();  // when the timer thread wakes next
  bool stopping = false;
  bool mismatch_logged = false;
  std::mutex write_mutex;
  std::thread timer;
  std::atomic<std::uint64_t> requests_sent{0};
  std::atomic<std::uint64_t> batches_sent{0};
  std::atomic<std::uint64_t> unacknowledged{0};

  bool availableLocked() const {
    return request_writer->matchedCount() > 0 && reply_reader->matchedCount() > 0 && !liveliness_lost;
  }

  // Resolves the listed calls (those still pending) outside any lock.
  void resolve(std::vector<std::pair<std::uint64_t, RpcReply>>& done) {
    std::vector<std::pair<std::promise<RpcReply>, RpcReply>> ready;
    {
      std::lock_guard lock(mutex);
      for (auto& [id, reply] : done) {
        auto it = pending.find(id);
        if (it == pending.end()) continue;
        reply.correlation_id = id;
        ready.emplace_back(std::move(it->second.promise), std::move(reply));
        pending.erase(it);
      }
    }
    for (auto& [promise, reply] : ready) promise.set_value(std::move(reply));
    done.clear();
  }

  void failAll(const Status& status) {
    std::vector<std::pair<std::promise<RpcReply>, RpcReply>> ready;
    {
      std::lock_guard lock(mutex);
      for (auto& [id, call] : pending) ready.emplace_back(std::move(call.promise), RpcReply{id, status, {}});
      pending.clear();
      batch.clear();
      batch_bytes = 0;
    }
    for (auto& [promise, reply] : ready) promise.set_value(std::move(reply));
  }

  // Writes one batch; on failure the calls in it become UNAVAILABLE.
  void send(std::vector<envelope::Request> requests) {
    if (requests.empty()) return;
    std::vector<std::uint64_t> ids;
    ids.reserve(requests.size());
    for (const auto& r : requests) ids.push_back(r.correlation_id());
    envelope::RequestBatch sample;
    sample.protocol_version(options.protocol_version);
    sample.client_id(options.client_id);
    sample.server_id(options.server_id);
    sample.requests(std::move(requests));
    Status written;
    // Counted before writing: the reply may arrive before write() returns.
    requests_sent.fetch_add(ids.size());
    batches_sent.fetch_add(1);
    {
      std::lock_guard lock(write_mutex);
      written = request_writer->write(sample);
    }
    if (!written.isOk()) {
      requests_sent.fetch_sub(ids.size());
      batches_sent.fetch_sub(1);
      std::vector<std::pair<std::uint64_t, RpcReply>> done;
      for (auto id : ids) {
        done.emplace_back(id, RpcReply{id,
                                       unavailable("cannot send to server '" + options.server_id +
                                                   "': " + written.message()),
                                       {}});
      }
      resolve(done);
    }
  }

  std::vector<envelope::Request> takeBatchLocked() {
    std::vector<envelope::Request> out;
    out.swap(batch);
    batch_bytes = 0;
    return out;
  }

  void sendCancel(const std::vector<std::uint64_t>& ids) {
    if (ids.empty()) return;
    envelope::CancelRequest cancel;
    cancel.protocol_version(options.protocol_version);
    cancel.client_id(options.client_id);
    cancel.correlation_ids(ids);
    std::lock_guard lock(write_mutex);
    (void)cancel_writer->write(cancel);
  }

  void onReplies(envelope::ReplyBatch&& replies) {
    // Replies to other clients of the same server share the topic; keep ours. (A DDS-SQL content
    // filter would need TypeObjects, which fastddsgen only emits with -typeobject.)
    if (replies.client_id() != options.client_id) return;
    std::vector<std::pair<std::uint64_t, RpcReply>> done;
    done.reserve(replies.replies().size());
    if (replies.protocol_version() != options.protocol_version) {
      {
        std::lock_guard lock(mutex);
        if (!mismatch_logged) {
          spdlog::error(
              "rpc client '{}': refusing replies of server '{}': protocol version {}, this client speaks {}",
              options.client_id, replies.server_id(), replies.protocol_version(), options.protocol_version);
        }
        mismatch_logged = true;
      }
      for (const auto& r : replies.replies()) {
        done.emplace_back(
            r.correlation_id(),
            RpcReply{0,
                     Status(StatusCode::kFailedPrecondition,
                            "protocol version mismatch: server '" + replies.server_id() + "' speaks " +
                                std::to_string(replies.protocol_version()) + ", this client speaks " +
                                std::to_string(options.protocol_version),
                            replies.server_id()),
                     {}});
      }
    } else {
      for (auto& r : replies.replies()) {
        if (r.accepted()) {
          std::lock_guard lock(mutex);
          if (auto it = pending.find(r.correlation_id()); it != pending.end())
            it->second.ack_by = Clock::time_point::max();
          continue;
        }
        done.emplace_back(r.correlation_id(),
                          RpcReply{0, statusFromWire(r.status()), std::move(r.payload())});
      }
    }
    resolve(done);
  }

  void onLiveliness(const fdds::LivelinessChangedStatus& status) {
    bool lost = false;
    {
      std::lock_guard lock(mutex);
      lost = status.alive_count == 0 && status.not_alive_count_change > 0;
      if (lost) liveliness_lost = true;
      if (status.alive_count_change > 0) liveliness_lost = false;
    }
    if (lost) {
      spdlog::warn("rpc client '{}': server '{}' lost (liveliness lease expired)", options.client_id,
                   options.server_id);
      failAll(unavailable("server '" + options.server_id + "' lost: liveliness lease expired"));
    }
  }

  void onMatched(const fdds::SubscriptionMatchedStatus& status) {
    if (status.current_count_change > 0) {
      std::lock_guard lock(mutex);
      liveliness_lost = false;
    }
    if (status.current_count == 0 && status.current_count_change < 0) {
      spdlog::warn("rpc client '{}': server '{}' lost (unmatched)", options.client_id, options.server_id);
      failAll(unavailable("server '" + options.server_id + "' lost: its reply writer went away"));
    }
  }

  // Flushes batches whose delay passed, resolves expired and cancelled calls.
  void timerLoop() {
    std::unique_lock lock(mutex);
    while (!stopping) {
      auto now = Clock::now();
      if (!batch.empty() && now >= batch_started + options.flush_delay) {
        auto requests = takeBatchLocked();
        lock.unlock();
        send(std::move(requests));
        lock.lock();
        continue;
      }
      std::vector<std::pair<std::uint64_t, RpcReply>> done;
      std::vector<std::uint64_t> tell_server;
      auto next = Clock::time_point::max();
      for (auto& [id, call] : pending) {
        if (call.deadline.cancelled()) {
          done.emplace_back(id, RpcReply{id, cancelled("call cancelled by the caller"), {}});
          tell_server.push_back(id);
        } else if (now >= call.deadline.at()) {
          done.emplace_back(id, RpcReply{id,
                                         deadlineExceeded("no reply from server '" + options.server_id +
                                                          "' before the deadline"),
                                         {}});
          tell_server.push_back(id);
        } else if (now >= call.ack_by) {
          unacknowledged.fetch_add(1);
          done.emplace_back(
              id, RpcReply{id,
                           unavailable(
                               "server '" + options.server_id + "' did not acknowledge the request within " +
                               std::to_string(options.ack_timeout.count()) +
                               " ms (lost while the server and this client re-discovered each other?)"),
                           {}});
          tell_server.push_back(id);
        } else {
          next = std::min({next, call.deadline.at(), call.ack_by});
        }
      }
      if (!done.empty()) {
        lock.unlock();
        resolve(done);
        sendCancel(tell_server);
        lock.lock();
        continue;
      }
      if (!batch.empty()) next = std::min(next, batch_started + options.flush_delay);
      next = std::min(next, now + (pending.empty() ? kIdlePeriod : kPollPeriod));
      timer_wake_at = next;
      wake.wait_until(lock, next);
      timer_wake_at = Clock::time_point::min();  // awake: callers need not notify
    }
  }
};

RpcClient::RpcClient(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

StatusOr<std::unique_ptr<RpcClient>> RpcClient::create(std::shared_ptr<Participant> participant,
                                                       RpcClientOptions options) {
  if (!validId(options.server_id)) {
    return invalidArgument("rpc client: server id '" + options.server_id +
                           "' must be non-empty and use only letters, digits, '-', '_' and '.'");
  }
  if (options.client_id.empty()) options.client_id = defaultClientId();
  if (!validId(options.client_id)) {
    return invalidArgument("rpc client: client id '" + options.client_id +
                           "' must use only letters, digits, '-', '_' and '.'");
  }
  if (options.protocol_version == 0) options.protocol_version = protocolVersion();
  if (options.max_batch_requests == 0) options.max_batch_requests = 1;

  auto impl = std::make_unique<Impl>();
  Impl* raw = impl.get();
  impl->participant = participant;
  impl->options = options;
  auto writer = Publisher<envelope::RequestBatchPubSubType>::create(
      participant, rpcRequestTopic(options.server_id), kRpcWriterProfile);
  if (!writer.isOk()) return writer.status();
  impl->request_writer = std::move(*writer);
  auto cancel = Publisher<envelope::CancelRequestPubSubType>::create(
      participant, rpcCancelTopic(options.server_id), kRpcWriterProfile);
  if (!cancel.isOk()) return cancel.status();
  impl->cancel_writer = std::move(*cancel);

  Subscriber<envelope::ReplyBatchPubSubType>::Callbacks callbacks;
  callbacks.on_sample = [raw](envelope::ReplyBatch&& batch, const fdds::SampleInfo&) {
    raw->onReplies(std::move(batch));
  };
  callbacks.on_liveliness = [raw](const fdds::LivelinessChangedStatus& s) { raw->onLiveliness(s); };
  callbacks.on_matched = [raw](const fdds::SubscriptionMatchedStatus& s) { raw->onMatched(s); };
  auto reader = Subscriber<envelope::ReplyBatchPubSubType>::create(
      participant, rpcReplyTopic(options.server_id), kRpcReaderProfile, std::move(callbacks));
  if (!reader.isOk()) return reader.status();
  impl->reply_reader = std::move(*reader);
  impl->timer = std::thread([raw] { raw->timerLoop(); });
  return std::unique_ptr<RpcClient>(new RpcClient(std::move(impl)));
}

RpcClient::~RpcClient() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->wake.notify_all();
  impl_->timer.join();
  impl_->reply_reader.reset();  // no more callbacks into impl_
  impl_->failAll(cancelled("rpc client destroyed"));
}

Status RpcClient::waitForServer(const Deadline& deadline) {
  while (!serverAvailable()) {
    if (deadline.expired()) {
      return unavailable("server '" + impl_->options.server_id +
                         "' not found before the deadline (requests " +
                         std::to_string(impl_->request_writer->matchedCount()) + " matched, replies " +
                         std::to_string(impl_->reply_reader->matchedCount()) + " matched)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return Status::ok();
}

bool RpcClient::serverAvailable() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->availableLocked();
}

std::future<RpcReply> RpcClient::call(std::string_view method, Bytes payload, Deadline deadline) {
  std::promise<RpcReply> promise;
  auto future = promise.get_future();
  std::vector<envelope::Request> to_send;
  bool wake_timer = false;
  {
    std::unique_lock lock(impl_->mutex);
    std::uint64_t id = impl_->next_id++;
    if (impl_->stopping) {
      promise.set_value(RpcReply{id, cancelled("rpc client shutting down"), {}});
      return future;
    }
    if (deadline.expired()) {
      promise.set_value(RpcReply{id,
                                 deadline.cancelled()
                                     ? cancelled("call cancelled before it was sent")
                                     : deadlineExceeded("deadline passed before the call was sent"),
                                 {}});
      return future;
    }
    if (!impl_->availableLocked()) {
      promise.set_value(
          RpcReply{id, unavailable("server '" + impl_->options.server_id + "' is not available"), {}});
      return future;
    }
    envelope::Request request;
    request.correlation_id(id);
    request.method(std::string(method));
    request.deadline_ns(deadlineToWireNs(deadline));
    request.acknowledge(impl_->options.ack_timeout.count() > 0);
    impl_->batch_bytes += payload.size() + method.size() + 32;
    request.payload(std::move(payload));
    // The timer thread wakes by itself at timer_wake_at; notify it only when this call needs it
    // earlier (an earlier deadline, or the flush delay of a new batch).
    Impl::Pending call{std::move(promise), std::move(deadline)};
    if (impl_->options.ack_timeout.count() > 0) call.ack_by = Clock::now() + impl_->options.ack_timeout;
    wake_timer = std::min(call.deadline.at(), call.ack_by) < impl_->timer_wake_at;
    impl_->pending.emplace(id, std::move(call));
    bool was_empty = impl_->batch.empty();
    impl_->batch.push_back(std::move(request));
    if (was_empty) impl_->batch_started = Clock::now();
    if (impl_->options.flush_delay.count() == 0 || impl_->batch.size() >= impl_->options.max_batch_requests ||
        impl_->batch_bytes >= impl_->options.max_batch_bytes) {
      to_send = impl_->takeBatchLocked();
    } else if (was_empty && impl_->batch_started + impl_->options.flush_delay < impl_->timer_wake_at) {
      wake_timer = true;
    }
  }
  if (!to_send.empty()) {
    impl_->send(std::move(to_send));
  }
  if (wake_timer) impl_->wake.notify_all();
  return future;
}

void RpcClient::flush() {
  std::vector<envelope::Request> to_send;
  {
    std::lock_guard lock(impl_->mutex);
    to_send = impl_->takeBatchLocked();
  }
  impl_->send(std::move(to_send));
}

std::size_t RpcClient::pendingCount() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->pending.size();
}

RpcClientStats RpcClient::stats() const {
  return RpcClientStats{impl_->requests_sent.load(), impl_->batches_sent.load(),
                        impl_->unacknowledged.load()};
}

const std::string& RpcClient::clientId() const { return impl_->options.client_id; }
const std::string& RpcClient::serverId() const { return impl_->options.server_id; }

}  // namespace asymov::transport
