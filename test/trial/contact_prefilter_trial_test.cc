// The contact prefilter (sim/contact_prefilter.h) on the composed model: a grasp trial with it is
// bitwise the trial without it.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenario/scenario_loader.h"
#include "sim/contact_prefilter.h"
#include "sim/scene_builder.h"
#include "trial/grasp_trial.h"

namespace rg {
namespace {

// A full-controller grasp trial of the composed model: the same state after every control tick.
TEST(ContactPrefilter, AGraspTrialIsBitwiseTheSame) {
  const Scenario s = load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml");
  ModelPtr model = build_model(s);
  const GraspTrialRunner runner(model.get(), s);
  auto run = [&](mjfConFilt filter, std::vector<double>& trace) {
    mjcb_contactfilter = filter;
    // an offset cell: the fingers meet the cup off-centre, and the trial regrasps
    const TrialResult r =
        runner.run(ControllerKind::kFull, {0.0125, 0.025}, 3, [&](const TrialTick& t) {
          const mjData* d = t.backend.data();
          trace.insert(trace.end(), d->qpos, d->qpos + model->nq);
          trace.push_back(d->ncon);
        });
    return r.record.outcome;
  };
  std::vector<double> with, without;
  const TrialOutcome a = run(contact_prefilter, with);
  const TrialOutcome b = run(nullptr, without);
  install_contact_prefilter();
  EXPECT_EQ(a, b);
  ASSERT_EQ(with.size(), without.size());
  EXPECT_TRUE(with == without) << "the trajectories differ";
}

}  // namespace
}  // namespace rg
