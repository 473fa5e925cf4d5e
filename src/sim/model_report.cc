#include "sim/model_report.h"

namespace rg {
namespace {

const char* joint_type(int t) {
  switch (t) {
    case mjJNT_FREE:
      return "free";
    case mjJNT_BALL:
      return "ball";
    case mjJNT_SLIDE:
      return "slide";
    default:
      return "hinge";
  }
}

const char* name_of(const mjModel* m, int type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "(unnamed)";
}

}  // namespace

void print_model_totals(std::FILE* out, const mjModel* m) {
  std::fprintf(out, "(timestep %.4g s, %d bodies, %d geoms, mass %.3f kg)", m->opt.timestep,
               m->nbody, m->ngeom, m->body_subtreemass[0]);
}

void print_model_elements(std::FILE* out, const mjModel* m) {
  std::fprintf(out, "\njoints (%d):\n", m->njnt);
  for (int j = 0; j < m->njnt; ++j) {
    std::fprintf(out,
                 "  %-14s %-6s range [%7.3f, %7.3f] rad  armature %.4f  damping %.3f  "
                 "frictionloss %.3f\n",
                 name_of(m, mjOBJ_JOINT, j), joint_type(m->jnt_type[j]), m->jnt_range[2 * j],
                 m->jnt_range[2 * j + 1], m->dof_armature[m->jnt_dofadr[j]],
                 m->dof_damping[m->jnt_dofadr[j]], m->dof_frictionloss[m->jnt_dofadr[j]]);
  }
  std::fprintf(out, "\nactuators (%d):\n", m->nu);
  for (int a = 0; a < m->nu; ++a) {
    const bool tendon = m->actuator_trntype[a] == mjTRN_TENDON;
    const int target = m->actuator_trnid[2 * a];
    std::fprintf(out, "  %-14s -> %s %-16s torque [%6.2f, %6.2f] N m\n",
                 name_of(m, mjOBJ_ACTUATOR, a), tendon ? "cable" : "joint",
                 name_of(m, tendon ? mjOBJ_TENDON : mjOBJ_JOINT, target),
                 m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
  }
  std::fprintf(out, "\ncables (fixed tendons, motor angle = sum coef * joint angle) (%d):\n",
               m->ntendon);
  for (int t = 0; t < m->ntendon; ++t) {
    std::fprintf(out, "  %-16s =", name_of(m, mjOBJ_TENDON, t));
    for (int w = m->tendon_adr[t]; w < m->tendon_adr[t] + m->tendon_num[t]; ++w) {
      if (m->wrap_type[w] == mjWRAP_JOINT) {
        std::fprintf(out, " %+.3f*%s", m->wrap_prm[w], name_of(m, mjOBJ_JOINT, m->wrap_objid[w]));
      }
    }
    std::fprintf(out, "\n");
  }
  std::fprintf(out, "\nsensors (%d):\n", m->nsensor);
  for (int i = 0; i < m->nsensor; ++i) {
    std::fprintf(out, "  %-14s type %d  cutoff %.3f\n", name_of(m, mjOBJ_SENSOR, i),
                 m->sensor_type[i], m->sensor_cutoff[i]);
  }
}

}  // namespace rg
