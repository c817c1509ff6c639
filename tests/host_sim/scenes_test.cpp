// Every scene completes with each of its scripted operators, meets its success criterion,
// makes none of the errors the paper counts, and the medication task finishes inside its
// five minutes; for both robots, each with its own layout (scene_fit.hpp). Under the
// sanitizers (TELEOP_TEST_SCALE < 1) only the short scenes run.
#include <gtest/gtest.h>

#include <ostream>

#include "host_sim/simulation.hpp"
#include "tests/support/test_scale.hpp"

namespace teleop::host_sim {
namespace {

using test_support::test_scale;

struct Case {
  std::string profile;
  std::string scene;
  std::string op;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.profile << " / " << c.scene << " / " << c.op;
}

std::vector<Case> cases() {
  std::vector<Case> c;
  for (const char* profile : {"tiago", "g1"}) {
    for (const Scene& s : all_scenes(profile)) {
      for (const std::string& op : scripted_operator_names()) {
        c.push_back({profile, s.name, op});
      }
    }
  }
  return c;
}

class SceneRun : public testing::TestWithParam<Case> {};

TEST_P(SceneRun, CompletesWithoutErrors_WhenScriptedOperatorDrives) {
  const Scene& scene = *find_scene(GetParam().scene, GetParam().profile);
  if (test_scale() < 1.0 && scene.max_seconds > 100.0) {
    GTEST_SKIP() << "long scene skipped at TELEOP_TEST_SCALE < 1";
  }
  const Strategy st =
      GetParam().op == "coordinated" ? Strategy::kCoordinated : Strategy::kSequential;
  auto op = std::make_unique<ScriptedOperator>(scene.plan(), st, 1);
  const ScriptedOperator* script = op.get();
  Simulation sim(scene, make_core_controller(GetParam().profile, scene.time_limit_s), std::move(op),
                 RunOptions{});
  sim.run();
  const TaskErrors e = sim.errors();
  EXPECT_TRUE(sim.success()) << scene.success_text;
  EXPECT_TRUE(script->finished());
  EXPECT_EQ(script->timeouts(), 0) << "an action of the plan gave up";
  EXPECT_EQ(e.collisions, 0);
  EXPECT_EQ(e.knocked_over, 0);
  EXPECT_EQ(e.spills, 0);
  EXPECT_EQ(e.failed_grasps, 0);
  EXPECT_EQ(e.failed_releases, 0);
  if (scene.time_limit_s > 0.0) {
    EXPECT_LE(sim.task_time_s(), scene.time_limit_s);
    EXPECT_TRUE(sim.status().has_time_limit);
    EXPECT_NEAR(sim.status().remaining_s, scene.time_limit_s - sim.t_s(), 0.01);
  }
  if (GetParam().profile == "g1") {
    EXPECT_DOUBLE_EQ(sim.measures().torso_active_s, 0.0)
        << "G1 has no lift: its plans press no torso pad";
  }
  // The measures saw the whole run.
  EXPECT_NEAR(sim.measures().run_s, sim.t_s(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(AllScenes, SceneRun, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<Case>& i) {
                           // TIAGo's names as they were, G1's prefixed.
                           const std::string p = i.param.profile == "tiago" ? "" : "g1_";
                           return p + i.param.scene + "_" + i.param.op;
                         });

TEST(SceneRegistry, HasTheCurriculumAndTheFourTasks_WhenListed) {
  for (const char* n :
       {"unimanual_translation", "unimanual_rotation", "unimanual_full", "bimanual_handover",
        "head_arm", "torso_arm", "base_arm", "head_torso_base_arm", "object_organization",
        "medication_preparation", "hydration", "laundry"}) {
    EXPECT_NE(find_scene(n), nullptr) << n;
  }
  EXPECT_NE(find_scene(default_scene_name()), nullptr);
  EXPECT_DOUBLE_EQ(find_scene("medication_preparation")->time_limit_s, 300.0);
}

TEST(SceneRegistry, G1HasItsOwnLayouts_OtherProfilesTiagos) {
  const Scene& tiago = *find_scene("unimanual_translation");
  const Scene& g1 = *find_scene("unimanual_translation", "g1");
  // G1's training table is higher and nearer (its fixed shoulders, its shorter reach).
  EXPECT_DOUBLE_EQ(tiago.layout.furniture[0].height_m, 0.55);
  EXPECT_DOUBLE_EQ(g1.layout.furniture[0].height_m, 0.85);
  EXPECT_LT(g1.layout.objects[0].x_m, tiago.layout.objects[0].x_m);
  EXPECT_EQ(&*find_scene("unimanual_translation", "srs"), &tiago);
  ASSERT_EQ(all_scenes("g1").size(), all_scenes().size());
  for (std::size_t i = 0; i < all_scenes().size(); ++i) {
    EXPECT_EQ(all_scenes("g1")[i].name, all_scenes()[i].name);
    EXPECT_EQ(all_scenes("g1")[i].success_text, all_scenes()[i].success_text);
  }
}

TEST(Strategies, CoordinatedOverlapsComponentsMore_WhenSamePlan) {
  const Scene& scene = *find_scene("base_arm");
  auto run = [&](Strategy st) {
    Simulation sim(scene, make_core_controller("tiago", 0.0),
                   std::make_unique<ScriptedOperator>(scene.plan(), st, 1), RunOptions{});
    sim.run();
    return sim.measures();
  };
  const measures::Measures seq = run(Strategy::kSequential);
  const measures::Measures coord = run(Strategy::kCoordinated);
  // The paper's figure (the mean of head-arm, torso-arm and base-arm): 0.03 s against 0.8 s
  // today; in any of the four pairs (head-base too): 0.2 s against 10 s.
  EXPECT_GT(coord.coordinated_s, seq.coordinated_s + 0.5);
  EXPECT_GT(coord.coordinated_any_pair_s, seq.coordinated_any_pair_s + 5.0);
  EXPECT_LT(coord.run_s, seq.run_s);
}

}  // namespace
}  // namespace teleop::host_sim
