#pragma once
// A cheaper way to the same contacts. MuJoCo 2.2.2 sends every geom pair whose bounding spheres
// overlap to its narrowphase. The table top's sphere (0.64 m) holds the whole hand and forearm,
// so on every step each robot geom met the table in box-capsule, box-box or (cylinders) libccd's
// MPR and came back without a contact (bench/grid_bench.cc measures the trial with and without).
//
// The filter keeps MuJoCo's own rule (a pair is tested when contype of one meets conaffinity of
// the other) and then discards a pair only when it cannot touch: the bounding spheres apart, or
// two oriented boxes, each enclosing its geom and padded by the pair's margins, separated along
// one of the 15 axes of the separating-axis theorem. A discarded pair is one whose narrowphase
// would have returned no contact, so the contact list, and with it every result, is unchanged
// (test/sim/contact_prefilter_test.cc compares the contacts of whole trials with and without it).

#include <mujoco/mujoco.h>

namespace rg {

// mjfConFilt: 1 discards the pair (g1, g2), 0 lets MuJoCo's narrowphase test it.
int contact_prefilter(const mjModel* m, mjData* d, int g1, int g2);

// Sets mjcb_contactfilter to contact_prefilter (a process-wide MuJoCo callback; the filter is a
// pure function of the model and state, so every thread and model may share it).
void install_contact_prefilter();

}  // namespace rg
