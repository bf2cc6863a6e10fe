// WorkerThreads: a fixed set of threads that run one parallel loop at a time — run(n, fn) calls
// fn(task, thread) for every task in [0, n), each task on one thread (thread 0 is the caller), and
// returns when all are done. Tasks are handed out in order, so a task's result must depend only on
// the task (and per-thread scratch), never on which thread ran it or when: the callers merge results
// by task index, which keeps their output the same for any number of threads.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace asymov {

class WorkerThreads {
 public:
  // threads <= 1: no extra thread (run() loops on the caller).
  explicit WorkerThreads(std::size_t threads) {
    for (std::size_t t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
  }
  ~WorkerThreads() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
  }
  WorkerThreads(const WorkerThreads&) = delete;
  WorkerThreads& operator=(const WorkerThreads&) = delete;

  std::size_t size() const { return workers_.size() + 1; }

  // Not reentrant: one run() at a time (the caller's thread takes part as thread 0).
  void run(std::size_t tasks, const std::function<void(std::size_t task, std::size_t thread)>& fn) {
    if (workers_.empty() || tasks <= 1) {
      for (std::size_t i = 0; i < tasks; ++i) fn(i, 0);
      return;
    }
    {
      std::lock_guard lock(mutex_);
      fn_ = &fn;
      tasks_ = tasks;
      next_ = 0;
      busy_ = workers_.size();
      ++generation_;
    }
    wake_.notify_all();
    drain(0);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return busy_ == 0; });
    fn_ = nullptr;
  }

 private:
  // Takes tasks until none is left.
  void drain(std::size_t thread) {
    while (true) {
      std::size_t task;
      {
        std::lock_guard lock(mutex_);
        if (next_ >= tasks_) return;
        task = next_++;
      }
      (*fn_)(task, thread);
    }
  }
  void work(std::size_t thread) {
    std::uint64_t seen = 0;
    while (true) {
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
        if (stopping_) return;
        seen = generation_;
      }
      drain(thread);
      {
        std::lock_guard lock(mutex_);
        --busy_;
      }
      done_.notify_one();
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t, std::size_t)>* fn_ = nullptr;
  std::size_t tasks_ = 0, next_ = 0, busy_ = 0;
  std::uint64_t generation_ = 0;
  bool stopping_ = false;
};

}  // namespace asymov
