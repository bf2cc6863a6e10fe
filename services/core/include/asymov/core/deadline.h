// Deadline and cancellation token: every long call in asymov takes one (OMPL's termination condition).
#pragma once

#include <atomic>
#include <chrono>
#include <memory>

namespace asymov {

using Clock = std::chrono::steady_clock;

// A shared flag that any thread may set to ask a running call to stop.
class CancelToken {
 public:
  CancelToken() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
  void cancel() const { flag_->store(true, std::memory_order_relaxed); }
  bool isCancelled() const { return flag_->load(std::memory_order_relaxed); }

 private:
  std::shared_ptr<std::atomic<bool>> flag_;
};

// A point in time after which a call should give up, plus an optional cancel token.
class Deadline {
 public:
  // No limit.
  Deadline() : at_(Clock::time_point::max()) {}
  explicit Deadline(Clock::time_point at, CancelToken token = {}) : at_(at), token_(std::move(token)) {}
  static Deadline in(std::chrono::duration<double> d, CancelToken token = {}) {
    return Deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(d), std::move(token));
  }
  static Deadline never() { return Deadline(); }

  bool expired() const { return token_.isCancelled() || Clock::now() >= at_; }
  bool cancelled() const { return token_.isCancelled(); }
  Clock::time_point at() const { return at_; }
  double secondsLeft() const {
    if (at_ == Clock::time_point::max()) return 1e18;
    return std::chrono::duration<double>(at_ - Clock::now()).count();
  }
  // The earlier of this deadline and now + d (keeps the cancel token).
  Deadline within(std::chrono::duration<double> d) const {
    auto other = Clock::now() + std::chrono::duration_cast<Clock::duration>(d);
    return Deadline(other < at_ ? other : at_, token_);
  }
  const CancelToken& token() const { return token_; }

 private:
  Clock::time_point at_;
  CancelToken token_;
};

}  // namespace asymov
