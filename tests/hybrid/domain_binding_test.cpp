// DomainBinding: the geometric meaning of the interface predicates, and PDDL/scene mismatches
// reported as input errors naming both files.
#include "test_support.h"

namespace asymov::hybrid::testing {
namespace {

struct Loaded {
  std::shared_ptr<const symbolic::GroundTask> task;
  geometry::Scene scene;
  std::shared_ptr<const geometry::CollisionWorld> world;
};

Loaded load(const std::string& problem) {
  Diagnostics d;
  Loaded l;
  auto task = symbolic::loadTask(source("problems/b1/domain.pddl"), problem, d);
  EXPECT_TRUE(task.isOk()) << d.toString();
  l.task = *task;
  auto scene = geometry::loadScene(source("problems/b1/scene.yaml"), d);
  EXPECT_TRUE(scene.isOk()) << d.toString();
  l.scene = *scene;
  l.world = *geometry::CollisionWorld::create(l.scene);
  return l;
}

TEST(DomainBinding, DerivesPositionMeaningsOfB1) {
  auto l = load(source("problems/b1/problem.pddl"));
  Diagnostics d;
  auto b = DomainBinding::create(*l.task, l.scene, *l.world, "problem.pddl", d);
  ASSERT_TRUE(b.isOk()) << d.toString();
  const auto& binding = **b;
  ASSERT_NE(binding.body("f2-bb"), nullptr);
  EXPECT_EQ(binding.body("f2-bb")->kind, SymbolicBody::Kind::kComposed);
  EXPECT_EQ(binding.body("f2-bb")->robot, "f2");
  EXPECT_EQ(binding.body("fb")->kind, SymbolicBody::Kind::kObject);
  EXPECT_EQ(binding.position("p_init_f1")->kind, PositionKind::kInitial);
  EXPECT_EQ(binding.position("p_ti_ta_fb_f1")->kind, PositionKind::kGraspApproach);
  EXPECT_EQ(binding.position("p_ti_ta_fb_f1")->object, "fb");
  EXPECT_EQ(binding.position("p_ta_ti_fb_f2")->kind, PositionKind::kAfterRelease);
  EXPECT_EQ(binding.position("p_ti_ta_f2-bb")->kind, PositionKind::kAfterGrasp);
  EXPECT_EQ(binding.position("p_ta_ti_f1-fb_goal")->kind, PositionKind::kRelease);
  EXPECT_EQ(binding.position("p_ta_ti_f1-fb_goal")->region, "goal");
  EXPECT_EQ(binding.position("p_ta_ti_f1-fb")->region, "");
  EXPECT_EQ(binding.position("p_goal_fb")->kind, PositionKind::kPlaced);
  EXPECT_EQ(binding.position("p_goal_fb")->region, "goal");
}

TEST(DomainBinding, ClassifiesActionsByTheirOnEffects) {
  auto l = load(source("problems/b1/problem.pddl"));
  Diagnostics d;
  auto b = DomainBinding::create(*l.task, l.scene, *l.world, "problem.pddl", d);
  ASSERT_TRUE(b.isOk());
  auto meanings = classifyActions(*l.task, **b);
  int motions = 0, composes = 0, decomposes = 0;
  for (std::size_t i = 0; i < meanings.size(); ++i) {
    const auto& a = l.task->actions()[i];
    if (a.name == "goto") {
      EXPECT_EQ(meanings[i].kind, ActionMeaning::Kind::kMotion) << a.toString();
      ++motions;
    } else if (a.name == "grasp") {
      EXPECT_EQ(meanings[i].kind, ActionMeaning::Kind::kCompose) << a.toString();
      ++composes;
    } else if (a.name == "ungrasp") {
      EXPECT_EQ(meanings[i].kind, ActionMeaning::Kind::kDecompose) << a.toString();
      ++decomposes;
    }
  }
  EXPECT_GT(motions, 0);
  EXPECT_GT(composes, 0);
  EXPECT_GT(decomposes, 0);
}

TEST(DomainBinding, RobotMissingFromSceneNamesBothFiles) {
  auto l = load(std::string(ASYMOV_TEST_DATA) + "/b1-unknown-robot.pddl");
  Diagnostics d;
  auto b = DomainBinding::create(*l.task, l.scene, *l.world, "b1-unknown-robot.pddl", d);
  ASSERT_FALSE(b.isOk());
  const std::string text = d.toString();
  EXPECT_NE(text.find("b1-unknown-robot.pddl"), std::string::npos) << text;
  EXPECT_NE(text.find("robot 'f3'"), std::string::npos) << text;
  EXPECT_NE(text.find("scene.yaml"), std::string::npos) << text;
}

TEST(DomainBinding, PositionWithoutGeometricMeaningIsAnError) {
  auto l = load(std::string(ASYMOV_TEST_DATA) + "/b1-meaningless-position.pddl");
  Diagnostics d;
  auto b = DomainBinding::create(*l.task, l.scene, *l.world, "b1-meaningless-position.pddl", d);
  ASSERT_FALSE(b.isOk());
  EXPECT_NE(d.toString().find("position 'p_nowhere' of 'f1' has no geometric meaning"), std::string::npos)
      << d.toString();
}

}  // namespace
}  // namespace asymov::hybrid::testing
