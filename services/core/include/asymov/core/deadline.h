// Deadline and cancellation token: every long call in asymov takes one (OMPL's termination condition).
#pragma once

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

namespace asymov {

using Clock = std::chrono::steady_clock;

// Time limits of at least this many seconds (about 31 years), and infinity, mean "no limit": a
// deadline that far away would overflow the clock's nanosecond count.
constexpr double kNoTimeLimitSeconds = 1e9;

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
  // `d` >= kNoTimeLimitSeconds, infinite or NaN: no limit (never an overflow).
  static Deadline in(std::chrono::duration<double> d, CancelToken token = {}) {
    if (!(d.count() < kNoTimeLimitSeconds)) return Deadline(Clock::time_point::max(), std::move(token));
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
    if (!(d.count() < kNoTimeLimitSeconds)) return *this;
    auto other = Clock::now() + std::chrono::duration_cast<Clock::duration>(d);
    return Deadline(other < at_ ? other : at_, token_);
  }
  const CancelToken& token() const { return token_; }

 private:
  Clock::time_point at_;
  CancelToken token_;
};

// Checks the text of a --time-limit option: "" when valid (a number > 0; "inf" and values
// >= kNoTimeLimitSeconds mean no limit), else why not. Used as a CLI11 validator by every binary.
inline std::string checkTimeLimitText(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0') return "the time limit must be a number of seconds, got '" + text + "'";
  if (std::isnan(v) || !(v > 0)) return "the time limit must be > 0 seconds (or inf), got '" + text + "'";
  return {};
}

}  // namespace asymov
