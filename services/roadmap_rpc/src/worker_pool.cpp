// WorkerPool: presence-driven worker list, a priority queue dispatched onto free worker slots, one
// thread per running attempt, bounded re-sends after a lost or hung worker, probes that re-admit a
// dropped worker once it answers again, and pause detection (a coordinator resumed after SIGSTOP
// does not blame its workers for the deadlines that passed while it was stopped).
#include "asymov/roadmap_rpc/worker_pool.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "asymov/roadmap_rpc/roadmap_codec.h"
#include "asymov/transport/presence.h"
#include "asymov/transport/rpc_client.h"

namespace asymov::roadmap_rpc {

using Clock = std::chrono::steady_clock;

class WorkerPool::Ticket {
 public:
  PoolRequest request;
  std::promise<PoolResponse> promise;
  std::shared_future<PoolResponse> future = promise.get_future().share();
  std::set<std::string> excluded;  // workers that failed this request
  int attempts = 0;
  Status last_error = unavailable("no roadmap worker tried");
  std::string last_worker;
};

namespace {

// The dispatcher ticks every 50 ms; a gap longer than this means this process was paused.
constexpr auto kPauseGap = std::chrono::milliseconds(1000);
// After a pause, DDS rediscovers the peers whose leases lapsed meanwhile: faults within this window
// after the pause are not blamed on the workers either.
constexpr auto kAfterPause = std::chrono::milliseconds(5000);
constexpr auto kProbeTimeout = std::chrono::milliseconds(3000);
constexpr auto kFirstProbeDelay = std::chrono::milliseconds(500);
constexpr auto kMaxProbeDelay = std::chrono::milliseconds(16000);

struct Worker {
  std::string id;
  transport::WorkerInfo info;  // as announced
  std::unique_ptr<transport::RpcClient> client;
  std::uint32_t slots = 1;
  std::uint32_t inflight = 0;
  std::uint64_t requests = 0;
  std::uint64_t scene_generation = 0;  // of the scene it loaded (0 = none)
  std::mutex scene_mutex;
  bool dropped = false;
  // While dropped: a probe (a status request) is running, or when the next one may start.
  bool probing = false;
  Clock::time_point next_probe;
  std::chrono::milliseconds probe_delay = kFirstProbeDelay;
  std::uint32_t full_slots = 0;  // while on probation (re-admitted, no real request answered yet)
};

}  // namespace

struct WorkerPool::Impl {
  std::shared_ptr<transport::Participant> participant;
  WorkerPoolOptions options;
  std::unique_ptr<transport::PresenceMonitor> monitor;

  mutable std::mutex mutex;
  std::condition_variable changed;
  bool stopping = false;
  std::map<std::string, std::shared_ptr<Worker>> workers;
  std::set<std::string> rejoined;  // presence saw these join (again) since the last sync
  std::deque<std::shared_ptr<Ticket>> queue;
  std::map<std::string, std::string> affinity;  // body -> worker holding its roadmap
  std::uint64_t scene_generation = 0;
  std::string scene_file, scene_text;
  std::vector<common::SceneFile> scene_files;
  Clock::time_point last_worker_seen = Clock::now();
  // Pause detection: the dispatcher's last tick, and the end of the last pause it saw.
  std::atomic<Clock::rep> last_tick{Clock::now().time_since_epoch().count()};
  std::optional<Clock::time_point> last_pause_end;  // none seen yet
  // statistics
  std::uint64_t submitted = 0, resent = 0, snapshot_resends = 0, failed = 0, pause_resends = 0;
  nlohmann::json dropped_log = nlohmann::json::array();
  nlohmann::json readmitted_log = nlohmann::json::array();
  nlohmann::json restarted_log = nlohmann::json::array();

  std::thread dispatcher;
  std::list<std::pair<std::thread, std::shared_ptr<std::atomic<bool>>>> runners;

  void run();
  void syncWorkers(std::unique_lock<std::mutex>& lock);
  std::shared_ptr<Worker> makeWorker(const transport::WorkerInfo& info);
  void probe(const std::shared_ptr<Worker>& worker, const transport::WorkerInfo& info);
  void startProbe(const std::shared_ptr<Worker>& worker, const transport::WorkerInfo& info);  // under mutex
  // True when this process was paused during [since, now] (or is resuming from a pause right now).
  bool pausedSince(Clock::time_point since) const {
    const auto tick = Clock::time_point(Clock::duration(last_tick.load()));
    const auto now = Clock::now();
    if (now - tick > kPauseGap) return true;
    return last_pause_end && (*last_pause_end >= since || now - *last_pause_end < kAfterPause);
  }
  std::shared_ptr<Worker> pickWorker(const Ticket& ticket) const;
  void execute(const std::shared_ptr<Ticket>& ticket, const std::shared_ptr<Worker>& worker);
  void dropWorker(const std::shared_ptr<Worker>& worker, const std::string& reason);
  void finish(const std::shared_ptr<Ticket>& ticket, StatusOr<transport::Bytes> payload);
  Status ensureScene(const std::shared_ptr<Worker>& worker, const Deadline& deadline);
  std::size_t usableCount() const {
    std::size_t n = 0;
    for (const auto& [id, w] : workers) n += !w->dropped && w->client->serverAvailable() ? 1 : 0;
    return n;
  }
};

StatusOr<std::shared_ptr<WorkerPool>> WorkerPool::create(std::shared_ptr<transport::Participant> participant,
                                                         WorkerPoolOptions options) {
  auto impl = std::make_unique<Impl>();
  impl->participant = participant;
  impl->options = options;
  Impl* raw = impl.get();
  auto monitor = transport::PresenceMonitor::create(
      participant, [raw](transport::PresenceEvent event, const transport::WorkerInfo& info) {
        if (info.role != kRoadmapRole) return;
        std::lock_guard<std::mutex> lock(raw->mutex);
        if (event == transport::PresenceEvent::kJoined) raw->rejoined.insert(info.worker_id);
        raw->changed.notify_all();
      });
  if (!monitor.isOk()) return monitor.status();
  impl->monitor = std::move(*monitor);
  std::shared_ptr<WorkerPool> pool(new WorkerPool(std::move(impl)));
  pool->impl_->dispatcher = std::thread([raw] { raw->run(); });
  return pool;
}

WorkerPool::WorkerPool(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stopping = true;
    impl_->changed.notify_all();
  }
  if (impl_->dispatcher.joinable()) impl_->dispatcher.join();
  for (auto& [thread, done] : impl_->runners) thread.join();
  for (auto& ticket : impl_->queue) impl_->finish(ticket, cancelled("the worker pool was shut down"));
  impl_->queue.clear();
}

std::shared_ptr<Worker> WorkerPool::Impl::makeWorker(const transport::WorkerInfo& info) {
  transport::RpcClientOptions client_options;
  client_options.server_id = info.worker_id;
  client_options.flush_delay = std::chrono::microseconds(0);
  auto client = transport::RpcClient::create(participant, client_options);
  if (!client.isOk()) {
    spdlog::warn("worker pool: cannot create a client for roadmap worker {}: {}", info.worker_id,
                 client.status().toString());
    return nullptr;
  }
  auto worker = std::make_shared<Worker>();
  worker->id = info.worker_id;
  worker->info = info;
  worker->client = std::move(*client);
  worker->slots = std::max<std::uint32_t>(1, info.capacity);
  if (options.max_slots_per_worker > 0) worker->slots = std::min(worker->slots, options.max_slots_per_worker);
  return worker;
}

// Probation: a dropped worker whose presence is live is sent one small request (status) through a
// fresh client; when it answers it is re-admitted with a clean slate (it loads the scene again, its
// roadmaps are sent with their snapshots). A failed probe doubles the delay to the next one.
void WorkerPool::Impl::probe(const std::shared_ptr<Worker>& worker, const transport::WorkerInfo& info) {
  auto fresh = makeWorker(info);
  Status st = fresh ? Status::ok() : unavailable("no client");
  if (fresh) st = fresh->client->waitForServer(Deadline::in(kProbeTimeout));
  if (st.isOk()) {
    StatusRequest request;
    request.protocol_version(transport::protocolVersion());
    st = fresh->client->call(kStatusMethod, encodeMessage(request), Deadline::in(kProbeTimeout)).get().status;
  }
  std::lock_guard<std::mutex> lock(mutex);
  worker->probing = false;
  auto it = workers.find(worker->id);
  if (stopping || it == workers.end() || it->second != worker || !worker->dropped) return;
  if (!st.isOk()) {
    worker->probe_delay = std::min(kMaxProbeDelay, 2 * worker->probe_delay);
    worker->next_probe = Clock::now() + worker->probe_delay;
    spdlog::info("worker pool: probe of roadmap worker {} failed ({}); next in {} ms", worker->id,
                 st.toString(), worker->probe_delay.count());
    return;
  }
  // On probation: one slot until it has answered a real request; dropped again, it waits longer.
  fresh->requests = worker->requests;
  fresh->full_slots = fresh->slots;
  fresh->slots = 1;
  fresh->probe_delay = std::min(kMaxProbeDelay, 2 * worker->probe_delay);
  it->second = fresh;
  readmitted_log.push_back({{"worker", worker->id}, {"pid", info.pid}});
  spdlog::info("worker pool: roadmap worker {} answers again: re-admitted ({} slots)", worker->id,
               fresh->slots);
  last_worker_seen = Clock::now();
  changed.notify_all();
}

void WorkerPool::Impl::startProbe(const std::shared_ptr<Worker>& worker, const transport::WorkerInfo& info) {
  worker->probing = true;
  auto done = std::make_shared<std::atomic<bool>>(false);
  runners.emplace_back(std::thread([this, worker, info, done] {
                         probe(worker, info);
                         done->store(true);
                       }),
                       done);
}

void WorkerPool::Impl::syncWorkers(std::unique_lock<std::mutex>& lock) {
  auto live = monitor->liveWorkers();
  std::vector<transport::WorkerInfo> to_add;
  const auto now = Clock::now();
  for (const auto& info : live) {
    if (info.role != kRoadmapRole) continue;
    auto it = workers.find(info.worker_id);
    if (it == workers.end()) {
      to_add.push_back(info);
      continue;
    }
    auto& w = it->second;
    const bool back = rejoined.count(info.worker_id) != 0;
    if ((w->info.pid != info.pid || w->info.host != info.host) && w->inflight == 0 && !w->probing) {
      // The same id, another process: a restart. What the old process held is gone.
      spdlog::info("worker pool: roadmap worker {} restarted (pid {} -> {})", w->id, w->info.pid, info.pid);
      restarted_log.push_back({{"worker", w->id}, {"old_pid", w->info.pid}, {"pid", info.pid}});
      for (auto a = affinity.begin(); a != affinity.end();)
        a = a->second == w->id ? affinity.erase(a) : std::next(a);
      workers.erase(it);
      to_add.push_back(info);
      continue;
    }
    if (w->dropped && w->inflight == 0 && !w->probing && (back || now >= w->next_probe)) startProbe(w, info);
  }
  // A dropped worker that presence does not list but whose server its client sees again is probed too.
  for (auto& [id, w] : workers) {
    if (w->dropped && w->inflight == 0 && !w->probing && now >= w->next_probe && w->client->serverAvailable())
      startProbe(w, w->info);
  }
  rejoined.clear();
  if (usableCount() > 0 || !to_add.empty()) last_worker_seen = Clock::now();
  if (to_add.empty()) return;
  lock.unlock();  // creating DDS endpoints takes a while; the mutex is not needed for it
  std::vector<std::shared_ptr<Worker>> added;
  for (const auto& info : to_add) {
    if (auto worker = makeWorker(info)) added.push_back(std::move(worker));
  }
  lock.lock();
  for (auto& worker : added) {
    spdlog::info("worker pool: roadmap worker {} joined ({} slots)", worker->id, worker->slots);
    workers[worker->id] = std::move(worker);
  }
  if (!added.empty()) last_worker_seen = Clock::now();
}

std::shared_ptr<Worker> WorkerPool::Impl::pickWorker(const Ticket& ticket) const {
  auto usable = [&](const std::shared_ptr<Worker>& w, bool allow_excluded) {
    return !w->dropped && w->inflight < w->slots && (allow_excluded || ticket.excluded.count(w->id) == 0) &&
           w->client->serverAvailable();
  };
  if (!ticket.request.affinity.empty()) {
    auto holder = affinity.find(ticket.request.affinity);
    if (holder != affinity.end()) {
      auto it = workers.find(holder->second);
      if (it != workers.end() && usable(it->second, false)) return it->second;
    }
  }
  for (bool allow_excluded : {false, true}) {
    std::shared_ptr<Worker> best;
    std::size_t best_load = 0;
    for (const auto& [id, w] : workers) {
      if (!usable(w, allow_excluded)) continue;
      std::size_t held = 0;
      for (const auto& [body, holder] : affinity) held += holder == id ? 1 : 0;
      const std::size_t load = 4 * w->inflight + held;
      if (!best || load < best_load) {
        best = w;
        best_load = load;
      }
    }
    if (best) return best;
    // Only workers that already failed this request are free: use one only when nobody else exists.
    bool others_exist = false;
    for (const auto& [id, w] : workers) others_exist |= !w->dropped && ticket.excluded.count(id) == 0;
    if (others_exist) return nullptr;
  }
  return nullptr;
}

void WorkerPool::Impl::run() {
  std::unique_lock<std::mutex> lock(mutex);
  while (!stopping) {
    changed.wait_for(lock, std::chrono::milliseconds(50));
    if (stopping) break;
    const auto now = Clock::now();
    const auto previous = Clock::time_point(Clock::duration(last_tick.load()));
    if (now - previous > kPauseGap) {
      last_pause_end = now;
      spdlog::warn(
          "worker pool: this process was paused for {:.1f} s; deadlines that passed meanwhile "
          "are not blamed on the workers",
          std::chrono::duration<double>(now - previous).count());
    }
    last_tick.store(now.time_since_epoch().count());
    syncWorkers(lock);
    // Reap finished attempt threads.
    for (auto it = runners.begin(); it != runners.end();) {
      if (it->second->load()) {
        it->first.join();
        it = runners.erase(it);
      } else {
        ++it;
      }
    }
    // Requests whose deadline passed, or that have nowhere to go.
    const bool no_workers = usableCount() == 0 && Clock::now() - last_worker_seen > options.no_worker_timeout;
    for (auto it = queue.begin(); it != queue.end();) {
      auto& ticket = *it;
      if (ticket->request.deadline.expired() || no_workers) {
        Status why =
            no_workers
                ? unavailable(
                      "no roadmap worker available for " + std::to_string(options.no_worker_timeout.count()) +
                      " ms" +
                      (ticket->attempts ? " (last error: " + ticket->last_error.toString() + ")" : ""))
                : (ticket->request.deadline.cancelled() ? cancelled("request cancelled")
                                                        : deadlineExceeded("request deadline expired"));
        auto t = ticket;
        it = queue.erase(it);
        finish(t, why);
      } else {
        ++it;
      }
    }
    // Dispatch: urgent first, then background, each in arrival order.
    for (auto priority : {Priority::kUrgent, Priority::kBackground}) {
      for (auto it = queue.begin(); it != queue.end();) {
        if ((*it)->request.priority != priority) {
          ++it;
          continue;
        }
        auto worker = pickWorker(**it);
        if (!worker) {
          ++it;
          continue;
        }
        auto ticket = *it;
        it = queue.erase(it);
        ++worker->inflight;
        ++worker->requests;
        auto done = std::make_shared<std::atomic<bool>>(false);
        runners.emplace_back(std::thread([this, ticket, worker, done] {
                               execute(ticket, worker);
                               done->store(true);
                             }),
                             done);
      }
    }
  }
}

Status WorkerPool::Impl::ensureScene(const std::shared_ptr<Worker>& worker, const Deadline& deadline) {
  std::uint64_t generation;
  std::string file, text;
  std::vector<common::SceneFile> files;
  {
    std::lock_guard<std::mutex> lock(mutex);
    generation = scene_generation;
    file = scene_file;
    text = scene_text;
    files = scene_files;
  }
  if (generation == 0) return failedPrecondition("worker pool: no scene set");
  std::lock_guard<std::mutex> scene_lock(worker->scene_mutex);
  if (worker->scene_generation == generation) return Status::ok();
  LoadSceneRequest request;
  request.protocol_version(transport::protocolVersion());
  request.file_name(file);
  request.yaml_text(text);
  request.files(std::move(files));
  auto reply = worker->client->call(kLoadSceneMethod, encodeMessage(request), deadline).get();
  if (!reply.status.isOk()) return reply.status;
  worker->scene_generation = generation;
  return Status::ok();
}

void WorkerPool::Impl::finish(const std::shared_ptr<Ticket>& ticket, StatusOr<transport::Bytes> payload) {
  PoolResponse response;
  if (!payload.isOk()) ++failed;
  response.payload = std::move(payload);
  response.worker = ticket->last_worker;
  response.attempts = ticket->attempts;
  ticket->promise.set_value(std::move(response));
}

void WorkerPool::Impl::dropWorker(const std::shared_ptr<Worker>& worker, const std::string& reason) {
  // Under mutex.
  if (worker->dropped) return;
  worker->dropped = true;
  worker->next_probe = Clock::now() + worker->probe_delay;
  std::vector<std::string> bodies;
  for (auto it = affinity.begin(); it != affinity.end();) {
    if (it->second == worker->id) {
      bodies.push_back(it->first);
      it = affinity.erase(it);
    } else {
      ++it;
    }
  }
  spdlog::warn("worker pool: dropping roadmap worker {} ({}); its {} roadmaps move to other workers",
               worker->id, reason, bodies.size());
  dropped_log.push_back({{"worker", worker->id}, {"reason", reason}, {"roadmaps", bodies.size()}});
}

void WorkerPool::Impl::execute(const std::shared_ptr<Ticket>& ticket, const std::shared_ptr<Worker>& worker) {
  const PoolRequest& request = ticket->request;
  ticket->attempts++;
  ticket->last_worker = worker->id;
  const Deadline deadline = request.deadline;
  // The earlier of the request's deadline and the attempt timeout (keeps the cancel token).
  const Deadline attempt = deadline.within(options.attempt_timeout);
  const auto started = Clock::now();
  Status st = Status::ok();
  transport::RpcReply reply;
  if (request.needs_scene) st = ensureScene(worker, attempt);
  bool holder = true;
  if (st.isOk()) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      auto it = affinity.find(request.affinity);
      holder = request.affinity.empty() || (it != affinity.end() && it->second == worker->id);
    }
    const bool elsewhere = !holder && !request.payload_elsewhere.empty();
    reply =
        worker->client->call(request.method, elsewhere ? request.payload_elsewhere : request.payload, attempt)
            .get();
    if (reply.status.code() == StatusCode::kNotFound && !elsewhere && !request.payload_elsewhere.empty()) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        ++snapshot_resends;
      }
      reply = worker->client->call(request.method, request.payload_elsewhere, attempt).get();
    }
    st = reply.status;
    if (request.needs_scene && st.code() == StatusCode::kFailedPrecondition &&
        st.message().find("no scene loaded") != std::string::npos) {
      // The process behind this id restarted since it loaded the scene (before presence said so).
      {
        std::lock_guard<std::mutex> scene_lock(worker->scene_mutex);
        worker->scene_generation = 0;
      }
      st = ensureScene(worker, attempt);
      if (st.isOk()) {
        reply = worker->client
                    ->call(request.method,
                           request.payload_elsewhere.empty() ? request.payload : request.payload_elsewhere,
                           attempt)
                    .get();
        st = reply.status;
      }
    }
  }
  std::unique_lock<std::mutex> lock(mutex);
  --worker->inflight;
  changed.notify_all();
  if (st.isOk()) {
    if (!request.affinity.empty()) affinity[request.affinity] = worker->id;
    if (worker->full_slots > 0) {  // probation passed
      worker->slots = worker->full_slots;
      worker->full_slots = 0;
    }
    lock.unlock();
    finish(ticket, std::move(reply.payload));
    return;
  }
  const bool request_over = deadline.expired();
  const bool worker_fault =
      !request_over && (st.code() == StatusCode::kUnavailable || st.code() == StatusCode::kDeadlineExceeded ||
                        st.code() == StatusCode::kCancelled);
  if (!worker_fault) {
    lock.unlock();
    finish(ticket, request_over && st.isOk() ? deadlineExceeded("request deadline expired") : st);
    return;
  }
  if (pausedSince(started)) {
    // This process was stopped while the attempt ran: the worker is not to blame. Run it again.
    ++pause_resends;
    --ticket->attempts;
    spdlog::warn(
        "worker pool: re-sending {} ({}) to any worker: this process was paused during the attempt "
        "on {} ({})",
        request.method, request.affinity.empty() ? "-" : request.affinity, worker->id, st.toString());
    queue.push_front(ticket);
    changed.notify_all();
    return;
  }
  dropWorker(worker,
             st.code() == StatusCode::kUnavailable
                 ? "lost: " + st.message()
                 : "no answer within " + std::to_string(options.attempt_timeout.count()) + " ms (hung?)");
  ticket->excluded.insert(worker->id);
  ticket->last_error = st;
  if (ticket->attempts >= options.max_attempts) {
    lock.unlock();
    finish(ticket, unavailable("gave up after " + std::to_string(ticket->attempts) +
                               " attempts; last: " + st.toString()));
    return;
  }
  ++resent;
  spdlog::warn("worker pool: re-sending {} ({}) after worker {} failed (attempt {}/{})", request.method,
               request.affinity.empty() ? "-" : request.affinity, worker->id, ticket->attempts + 1,
               options.max_attempts);
  ticket->request.priority = Priority::kUrgent;
  queue.push_front(ticket);
  changed.notify_all();
}

Status WorkerPool::waitForWorkers(std::size_t n, const Deadline& deadline) {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  while (impl_->usableCount() < n) {
    if (deadline.expired()) {
      return unavailable("waited for " + std::to_string(n) + " roadmap worker(s) (role '" + kRoadmapRole +
                         "'), found " + std::to_string(impl_->usableCount()) + " on domain " +
                         std::to_string(impl_->participant->options().domain_id));
    }
    impl_->changed.wait_for(lock, std::chrono::milliseconds(20));
  }
  return Status::ok();
}

std::size_t WorkerPool::recoverableWorkers() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::set<std::string> live;
  for (const auto& info : impl_->monitor->liveWorkers()) live.insert(info.worker_id);
  std::size_t n = 0;
  for (const auto& [id, w] : impl_->workers) {
    const bool available = w->client->serverAvailable();
    n += (!w->dropped && available) || (w->dropped && (w->probing || available || live.count(id))) ? 1 : 0;
  }
  return n;
}

std::vector<std::string> WorkerPool::usableWorkers() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<std::string> out;
  for (const auto& [id, w] : impl_->workers) {
    if (!w->dropped && w->client->serverAvailable()) out.push_back(id);
  }
  return out;
}

void WorkerPool::setScene(const std::string& file_name, const std::string& yaml_text,
                          std::vector<common::SceneFile> files) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->scene_generation != 0 && impl_->scene_file == file_name && impl_->scene_text == yaml_text &&
      impl_->scene_files == files)
    return;
  impl_->scene_file = file_name;
  impl_->scene_text = yaml_text;
  impl_->scene_files = std::move(files);
  ++impl_->scene_generation;
  impl_->affinity.clear();  // the workers drop their roadmaps with a new scene
}

std::shared_ptr<WorkerPool::Ticket> WorkerPool::submit(PoolRequest request) {
  auto ticket = std::make_shared<Ticket>();
  ticket->request = std::move(request);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  ++impl_->submitted;
  if (impl_->stopping) {
    impl_->finish(ticket, cancelled("the worker pool was shut down"));
    return ticket;
  }
  impl_->queue.push_back(ticket);
  impl_->changed.notify_all();
  return ticket;
}

void WorkerPool::promote(const std::shared_ptr<Ticket>& ticket) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto it = std::find(impl_->queue.begin(), impl_->queue.end(), ticket);
  if (it == impl_->queue.end()) return;
  ticket->request.priority = Priority::kUrgent;
  impl_->queue.erase(it);
  impl_->queue.push_front(ticket);
  impl_->changed.notify_all();
}

PoolResponse WorkerPool::wait(const std::shared_ptr<Ticket>& ticket) { return ticket->future.get(); }

nlohmann::json WorkerPool::statistics() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  nlohmann::json per_worker = nlohmann::json::object();
  for (const auto& [id, w] : impl_->workers)
    per_worker[id] = {{"requests", w->requests}, {"dropped", w->dropped}};
  return {{"requests", impl_->submitted},
          {"resent_requests", impl_->resent},
          {"snapshot_resends", impl_->snapshot_resends},
          {"failed_requests", impl_->failed},
          {"dropped_workers", impl_->dropped_log},
          {"readmitted_workers", impl_->readmitted_log},
          {"restarted_workers", impl_->restarted_log},
          {"pause_resends", impl_->pause_resends},
          {"workers", per_worker}};
}

std::uint64_t WorkerPool::resentCount() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->resent;
}

}  // namespace asymov::roadmap_rpc
