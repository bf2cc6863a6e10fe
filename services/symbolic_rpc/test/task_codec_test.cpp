// Unit tests of the task service wire helpers: CDR round trips, malformed and version-mismatched
// payloads, packed-state validation, heuristic kind names.
#include "asymov/symbolic_rpc/task_codec.h"

#include <gtest/gtest.h>

#include "asymov/idl/task.h"

namespace asymov::symbolic_rpc {
namespace {

task::EvaluateRequest sampleRequest() {
  task::EvaluateRequest request;
  request.protocol_version(transport::protocolVersion());
  request.problem_id("gripper-1");
  request.heuristic("ff");
  request.num_states(2);
  request.state_words({0x5ULL, 0xffffffffffffffffULL});
  request.cost_override({1.0, 2.5, 3.0});
  return request;
}

TEST(TaskCodecTest, EvaluateRequestRoundTrips) {
  auto bytes = encodeMessage(sampleRequest());
  auto decoded = decodeMessage<task::EvaluateRequest>(bytes, "evaluate request");
  ASSERT_TRUE(decoded.isOk()) << decoded.status().toString();
  EXPECT_EQ(decoded->problem_id(), "gripper-1");
  EXPECT_EQ(decoded->heuristic(), "ff");
  EXPECT_EQ(decoded->num_states(), 2u);
  EXPECT_EQ(decoded->state_words(), (std::vector<std::uint64_t>{0x5ULL, 0xffffffffffffffffULL}));
  EXPECT_EQ(decoded->cost_override(), (std::vector<double>{1.0, 2.5, 3.0}));
}

TEST(TaskCodecTest, TruncatedPayloadIsInvalidArgument) {
  auto bytes = encodeMessage(sampleRequest());
  bytes.resize(bytes.size() / 2);
  auto decoded = decodeMessage<task::EvaluateRequest>(bytes, "evaluate request");
  EXPECT_EQ(decoded.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(decoded.status().message().find("malformed evaluate request"), std::string::npos)
      << decoded.status().toString();
  auto empty = decodeMessage<task::EvaluateRequest>({}, "evaluate request");
  EXPECT_EQ(empty.status().code(), StatusCode::kInvalidArgument);
}

// Regression guard: a length field claiming 2^32-1 elements must not allocate or crash.
TEST(TaskCodecTest, HugeSequenceLengthIsInvalidArgument) {
  task::EvaluateReply reply;
  reply.protocol_version(transport::protocolVersion());
  auto bytes = encodeMessage(reply);
  ASSERT_GE(bytes.size(), 12u);  // encapsulation, version, sequence length
  for (std::size_t i = bytes.size() - 4; i < bytes.size(); ++i) bytes[i] = 0xff;
  auto decoded = decodeMessage<task::EvaluateReply>(bytes, "evaluate reply");
  EXPECT_EQ(decoded.status().code(), StatusCode::kInvalidArgument) << decoded.status().toString();
}

TEST(TaskCodecTest, OtherProtocolVersionIsFailedPrecondition) {
  auto request = sampleRequest();
  request.protocol_version(transport::protocolVersion() + 1);
  auto decoded = decodeMessage<task::EvaluateRequest>(encodeMessage(request), "evaluate request");
  EXPECT_EQ(decoded.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(decoded.status().message().find("protocol version"), std::string::npos);
}

TEST(TaskCodecTest, StateFromWordsChecksSizeAndSpareBits) {
  std::vector<std::uint64_t> words{0b1011ULL};
  auto state = stateFromWords(words, 10);
  ASSERT_TRUE(state.isOk());
  EXPECT_TRUE(state->test(0));
  EXPECT_FALSE(state->test(2));
  EXPECT_TRUE(state->test(3));
  EXPECT_EQ(state->count(), 3u);
  EXPECT_EQ(stateFromWords(words, 100).status().code(), StatusCode::kInvalidArgument);  // needs 2 words
  std::vector<std::uint64_t> spare{std::uint64_t{1} << 10};
  auto bad = stateFromWords(spare, 10);
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(bad.status().message().find("beyond"), std::string::npos);
  std::vector<std::uint64_t> full{~std::uint64_t{0}};
  EXPECT_TRUE(stateFromWords(full, 64).isOk());
}

TEST(TaskCodecTest, HeuristicKindNames) {
  for (auto kind : {HeuristicKind::kFF, HeuristicKind::kAdd, HeuristicKind::kMax}) {
    auto parsed = parseHeuristicKind(heuristicKindName(kind));
    ASSERT_TRUE(parsed.isOk());
    EXPECT_EQ(*parsed, kind);
  }
  auto bad = parseHeuristicKind("lmcut");
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(bad.status().message().find("lmcut"), std::string::npos);
}

}  // namespace
}  // namespace asymov::symbolic_rpc
