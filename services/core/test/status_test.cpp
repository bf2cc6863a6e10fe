// Tests of Status, StatusOr, Deadline and Diagnostics.
#include "asymov/core/status.h"

#include <gtest/gtest.h>

#include <thread>

#include "asymov/core/deadline.h"
#include "asymov/core/diagnostics.h"

namespace asymov {
namespace {

TEST(Status, FormatsCodeMessageAndSource) {
  Status s(StatusCode::kUnavailable, "worker gone", "rw-1");
  EXPECT_FALSE(s.isOk());
  EXPECT_EQ(s.toString(), "UNAVAILABLE: worker gone [rw-1]");
  EXPECT_TRUE(Status::ok().isOk());
}

TEST(StatusOr, HoldsValueOrStatus) {
  StatusOr<int> v = 3;
  ASSERT_TRUE(v.isOk());
  EXPECT_EQ(*v, 3);
  StatusOr<int> e = invalidArgument("bad");
  EXPECT_FALSE(e.isOk());
  EXPECT_EQ(e.status().code(), StatusCode::kInvalidArgument);
}

TEST(Deadline, ExpiresAndCancels) {
  EXPECT_FALSE(Deadline::never().expired());
  auto d = Deadline::in(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(d.expired());
  CancelToken t;
  Deadline c(Clock::time_point::max(), t);
  EXPECT_FALSE(c.expired());
  t.cancel();
  EXPECT_TRUE(c.expired());
  EXPECT_TRUE(c.cancelled());
}

TEST(Diagnostics, FormatsFileLineColumn) {
  Diagnostics d;
  d.error("a.pddl", 3, 7, "undefined predicate 'foo'");
  d.error("b.yaml", 2, 0, "missing key");
  EXPECT_EQ(d.toString(), "a.pddl:3:7: undefined predicate 'foo'\nb.yaml:2: missing key\n");
}

}  // namespace
}  // namespace asymov
