// Unit tests of the coordinator service's input checks, without DDS: client file names (a request
// must not write outside its private folder) and the defaults of a ROS 2 request.
#include "coordinator_service.h"

#include <gtest/gtest.h>

#include "ros2_frontend.h"

namespace asymov::coordinator {
namespace {

TEST(CheckInputFileName, AcceptsPlainNamesOnly) {
  EXPECT_TRUE(checkInputFileName("scene.yaml", "scene").isOk());
  EXPECT_TRUE(checkInputFileName("my problem.pddl", "problem").isOk());
  for (const char* bad : {"", ".", "..", "../etc/passwd", "/tmp/x.pddl", "a/b.pddl"}) {
    Status st = checkInputFileName(bad, "domain");
    EXPECT_EQ(st.code(), StatusCode::kInvalidArgument) << bad;
    EXPECT_NE(st.message().find("domain"), std::string::npos) << st.message();
  }
}

TEST(FromRos2, FillsDefaultsAndKeepsTheFiles) {
  ros2::PlanRequestMsg msg;
  msg.correlation_id = "node-7";
  msg.scene_yaml = "scene text";
  msg.problem_pddl = "(define (problem p))";
  msg.problem_file_name = "p.pddl";
  const auto r = fromRos2(msg);
  EXPECT_EQ(r.request_id(), "node-7");
  EXPECT_EQ(r.seed(), 1u);
  EXPECT_DOUBLE_EQ(r.time_limit(), 60.0);
  EXPECT_EQ(r.scene().name(), "scene.yaml");
  EXPECT_EQ(r.scene().text(), "scene text");
  EXPECT_EQ(r.problem().name(), "p.pddl");
  EXPECT_TRUE(r.learning() && r.back_propagation() && r.least_commitment());
  msg.seed = 9;
  msg.time_limit = 5;
  EXPECT_EQ(fromRos2(msg).seed(), 9u);
  EXPECT_DOUBLE_EQ(fromRos2(msg).time_limit(), 5.0);
}

}  // namespace
}  // namespace asymov::coordinator
