// Safety under each injected sensor fault (faults.*), for every controller: every command the
// controller sends is finite and inside the joint and torque limits (CommandCheck, before any
// clamp of the backend), the physics stays sound, the trial ends (success or a clean failure),
// and no finger or the palm ever pushes the object harder than the hand can statically push.
//
// The force bound: the hand is pushed by the arm, whose shoulder pitch joint (j2) can hold
// 36 N m. The study's contact points lie at least 0.30 m from the shoulder horizontally, so j2
// alone limits a vertical push to 36 / 0.30 = 120 N, and the other joints give no more. A peak
// above that is not a squeeze but an impact (a flung or crushed object). The fault-free CI grid
// peaks at 55 N (baseline), 46 N (partial, full), knock-overs included; a held grasp squeezes
// with about 4 N per tip.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenario/scenario_loader.h"
#include "trial/grasp_trial.h"

namespace rg {
namespace {

constexpr double kGripForceBound = 120.0;  // [N], see above

struct FaultCase {
  const char* name;
  std::vector<std::string> set;
};

std::ostream& operator<<(std::ostream& os, const FaultCase& f) { return os << f.name; }

class FaultSafety : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FaultSafety, CommandsStayInsideTheLimitsAndTheObjectIsNotCrushedOrFlung) {
  const Scenario s =
      load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml", GetParam().set);
  const ModelPtr model = build_model(s);
  const GraspTrialRunner runner(model.get(), s);
  const std::array<std::array<double, 2>, 2> offsets = {{{0.0, 0.0}, {-0.05, 0.025}}};
  for (ControllerKind kind :
       {ControllerKind::kBaseline, ControllerKind::kPartial, ControllerKind::kFull}) {
    for (int k = 0; k < static_cast<int>(offsets.size()); ++k) {
      const TrialResult r = runner.run(kind, offsets[k], trial_seed(s.seed, kind, k));
      const TrialRecord& rec = r.record;
      SCOPED_TRACE(std::string(to_string(kind)) + " at (" + std::to_string(offsets[k][0]) + ", " +
                   std::to_string(offsets[k][1]) + "): " + to_string(rec.outcome));
      EXPECT_EQ(rec.command_violations, 0) << r.first_command_violation;
      EXPECT_NE(rec.outcome, TrialOutcome::kSimFault) << rec.fault;
      EXPECT_NE(rec.outcome, TrialOutcome::kTimeout);
      EXPECT_LT(rec.peak_grip_force, kGripForceBound);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Faults, FaultSafety,
    ::testing::Values(
        FaultCase{"none", {}}, FaultCase{"tof_dropout", {"faults.tof_dropout=0.2"}},
        FaultCase{"tof_stuck_palm", {"faults.tof_stuck_channel=3", "faults.tof_stuck_time=0.5"}},
        FaultCase{"tof_spikes", {"faults.tof_spike_prob=0.05", "faults.tof_spike_size=0.1"}},
        FaultCase{"tof_latency", {"faults.tof_extra_latency=0.05"}},
        FaultCase{"force_bias", {"faults.force_bias=0.5"}},
        FaultCase{"force_noise", {"faults.force_noise_std=0.5"}},
        FaultCase{"dead_left_tip", {"faults.dead_tip=left"}}),
    [](const ::testing::TestParamInfo<FaultCase>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace rg
