#include "study/clutter_scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/error.h"
#include "sim/data_paths.h"
#include "sim/scene_builder.h"
#include "trial/object_upright.h"

namespace rg {
namespace {

constexpr double kTouchGap = 0.003;    // [m] between neighbours put against each other
constexpr double kDropHeight = 0.002;  // [m] objects are put this far above the shelf

// Horizontal radius of body `b`'s footprint: its geoms' extents around the body origin.
double footprint_radius(const mjModel* m, int b) {
  double r = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != b || m->geom_contype[g] == 0) continue;
    const mjtNum* p = m->geom_pos + 3 * g;
    const mjtNum* s = m->geom_size + 3 * g;
    double half = m->geom_rbound[g];
    if (m->geom_type[g] == mjGEOM_CYLINDER || m->geom_type[g] == mjGEOM_SPHERE) half = s[0];
    if (m->geom_type[g] == mjGEOM_BOX) half = std::hypot(s[0], s[1]);
    if (m->geom_type[g] == mjGEOM_BOX && std::hypot(p[0], p[1]) > 1e-6) {
      half = std::max(s[0], std::max(s[1], s[2]));  // a thin wall box: its longest half side
    }
    r = std::max(r, std::hypot(p[0], p[1]) + half);
  }
  return r;
}

double top_height(const mjModel* m, int b) {
  double top = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != b || m->geom_contype[g] == 0) continue;
    const mjtNum* s = m->geom_size + 3 * g;
    double half = m->geom_rbound[g];
    if (m->geom_type[g] == mjGEOM_CYLINDER) half = s[1];
    if (m->geom_type[g] == mjGEOM_SPHERE) half = s[0];
    if (m->geom_type[g] == mjGEOM_BOX) {
      mjtNum mat[9];
      mju_quat2Mat(mat, m->geom_quat + 4 * g);
      half = 0;
      for (int j = 0; j < 3; ++j) half += std::abs(mat[6 + j]) * s[j];
    }
    top = std::max(top, m->geom_pos[3 * g + 2] + half);
  }
  return top;
}

}  // namespace

const char* to_string(ObjectPlace place) {
  switch (place) {
    case ObjectPlace::kShelf:
      return "shelf";
    case ObjectPlace::kBin:
      return "bin";
    case ObjectPlace::kElsewhere:
      return "elsewhere";
    case ObjectPlace::kParked:
      break;
  }
  return "parked";
}

std::vector<std::string> clutter_kinds(const ClutterConfig& config) {
  std::vector<std::string> kinds;
  for (const std::string& kind : config.kinds) {
    if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end()) {
      throw ConfigError("clutter.kinds: '" + kind + "' is listed twice");
    }
    if (kind.find_first_of("/.") != std::string::npos ||
        !std::filesystem::exists(std::filesystem::path(data_root()) / "models" / "objects" /
                                 (kind + ".xml"))) {
      throw ConfigError("clutter.kinds: '" + printable(kind) +
                        "' is not an object kind; fix: use kinds of models/objects/ " +
                        "(apple, coffee, cup, can, bowl)");
    }
    kinds.push_back(kind);
  }
  if (kinds.empty()) throw ConfigError("clutter.kinds: list at least one object kind");
  return kinds;
}

std::vector<ObjectSpec> clutter_pool(const ClutterConfig& config) {
  std::vector<ObjectSpec> pool;
  for (const std::string& kind : clutter_kinds(config)) {
    for (int k = 0; k < config.pool_per_kind; ++k) {
      pool.push_back({kind + "_" + std::to_string(k), kind, 1.0, 0.0, 0.0});
    }
  }
  return pool;
}

ClutterScene::ClutterScene(const mjModel* m, const ClutterConfig& config, double shelf_z)
    : m_(m), config_(config) {
  const int board = mj_name2id(m, mjOBJ_GEOM, "shelf_board");
  const mjtNum* q = board >= 0 ? m->geom_quat + 4 * board : nullptr;
  if (board < 0 || m->geom_type[board] != mjGEOM_BOX || m->geom_bodyid[board] != 0 || q[0] != 1.0) {
    throw ConfigError(
        "model.scene: no axis-aligned box geom 'shelf_board' in the worldbody (the clutter "
        "study's shelf); use models/scenes/shelf.xml");
  }
  shelf_.surface_z = shelf_z;
  shelf_.front_x = m->geom_pos[3 * board] - m->geom_size[3 * board];
  shelf_.back_x = m->geom_pos[3 * board] + m->geom_size[3 * board];
  shelf_.half_width = m->geom_size[3 * board + 1];
  for (const ObjectSpec& spec : clutter_pool(config)) {
    ClutterObject o;
    o.name = spec.name;
    o.kind = spec.kind;
    o.body = mj_name2id(m, mjOBJ_BODY, spec.name.c_str());
    if (o.body < 0) throw ConfigError("clutter: the model has no object body '" + o.name + "'");
    o.radius = footprint_radius(m, o.body);
    o.has_upright = has_upright(m, o.body);
    o.bottom = object_bottom_depth(m, o.body);
    o.height = o.bottom + top_height(m, o.body);
    objects_.push_back(o);
  }
  const int site = mj_name2id(m, mjOBJ_SITE, "place_bin");
  if (site < 0) {
    throw ConfigError(
        "model.scene: no site 'place_bin' (the clutter study's place bin); use "
        "models/scenes/shelf.xml");
  }
  bin_.x = m->site_pos[3 * site];
  bin_.y = m->site_pos[3 * site + 1];
  bin_.bottom_z = m->site_pos[3 * site + 2];
  if (config.count > static_cast<int>(objects_.size())) {
    throw ConfigError("clutter.count: " + std::to_string(config.count) + " objects but a pool of " +
                      std::to_string(objects_.size()) + "; raise clutter.pool_per_kind");
  }
}

ObjectPlace ClutterScene::where(const mjData* d, int i) const {
  const mjtNum* p = d->xpos + 3 * objects_[i].body;
  if (p[0] < -1.0) return ObjectPlace::kParked;
  if (std::abs(p[0] - bin_.x) < bin_.half_size + 0.01 &&
      std::abs(p[1] - bin_.y) < bin_.half_size + 0.01 && p[2] > bin_.bottom_z - 0.01 &&
      p[2] < bin_.bottom_z + 0.2) {
    return ObjectPlace::kBin;
  }
  // on the shelf board: above it and within its extent
  if (p[2] > shelf_.surface_z - 0.01 && p[2] < shelf_.surface_z + 0.3 && p[0] > shelf_.front_x &&
      p[0] < shelf_.back_x && std::abs(p[1]) < shelf_.half_width) {
    return ObjectPlace::kShelf;
  }
  return ObjectPlace::kElsewhere;
}

int ClutterScene::count_on_shelf(const mjData* d) const {
  int n = 0;
  for (int i = 0; i < static_cast<int>(objects_.size()); ++i)
    n += where(d, i) == ObjectPlace::kShelf;
  return n;
}

int ClutterScene::index_of_body(int body) const {
  for (int i = 0; i < static_cast<int>(objects_.size()); ++i) {
    if (objects_[i].body == body) return i;
  }
  return -1;
}

void ClutterScene::put(const mjModel* m, mjData* d, int i, double x, double y, double yaw) const {
  const int joint = m->body_jntadr[objects_[i].body];
  mjtNum* q = d->qpos + m->jnt_qposadr[joint];
  q[0] = x;
  q[1] = y;
  q[2] = shelf_.surface_z + objects_[i].bottom + kDropHeight;
  q[3] = std::cos(0.5 * yaw);
  q[4] = q[5] = 0.0;
  q[6] = std::sin(0.5 * yaw);
  mju_zero(d->qvel + m->jnt_dofadr[joint], 6);
  // body positions for the free-spot checks that follow
  mj_kinematics(m, d);
}

void ClutterScene::park(mjData* d, int i) const {
  // parked on the floor, out of the camera's view, one spot per pool object
  const int joint = m_->body_jntadr[objects_[i].body];
  mjtNum* q = d->qpos + m_->jnt_qposadr[joint];
  q[0] = -1.5 - 0.25 * (i % 6);
  q[1] = 1.5 + 0.25 * (i / 6);
  q[2] = objects_[i].bottom + kDropHeight;  // on the floor; where() reads x < -1 as parked
  q[3] = 1.0;
  q[4] = q[5] = q[6] = 0.0;
  mju_zero(d->qvel + m_->jnt_dofadr[joint], 6);
  mj_kinematics(m_, d);
}

void ClutterScene::park_all(mjData* d) const {
  for (int i = 0; i < static_cast<int>(objects_.size()); ++i) park(d, i);
}

bool ClutterScene::upright(const mjData* d, int i) const {
  // body z axis in the world: the third column of xmat
  if (!objects_[i].has_upright) return true;
  return d->xmat[9 * objects_[i].body + 8] > std::cos(M_PI / 6.0);
}

bool ClutterScene::free_spot(const mjData* d, int i, double x, double y, double min_gap) const {
  for (int j = 0; j < static_cast<int>(objects_.size()); ++j) {
    if (j == i || where(d, j) != ObjectPlace::kShelf) continue;
    const mjtNum* p = d->xpos + 3 * objects_[j].body;
    const double gap = std::hypot(p[0] - x, p[1] - y) - objects_[i].radius - objects_[j].radius;
    if (gap < min_gap - 1e-9) return false;
  }
  return true;
}

int ClutterScene::fill(const mjModel* m, mjData* d, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int added = 0;
  for (int tries = 0; tries < 40 * config_.count && count_on_shelf(d) < config_.count; ++tries) {
    // a kind not on the shelf yet first (Fig. 5b: one object of each kind), then any
    std::vector<int> parked, new_kind;
    for (int i = 0; i < static_cast<int>(objects_.size()); ++i) {
      if (where(d, i) != ObjectPlace::kParked) continue;
      parked.push_back(i);
      bool shown = false;
      for (int j = 0; j < static_cast<int>(objects_.size()); ++j) {
        shown =
            shown || (objects_[j].kind == objects_[i].kind && where(d, j) == ObjectPlace::kShelf);
      }
      if (!shown) new_kind.push_back(i);
    }
    if (parked.empty()) break;
    if (!new_kind.empty()) parked = new_kind;
    const int i = parked[static_cast<std::size_t>(unit(rng) * parked.size()) % parked.size()];
    const ClutterObject& o = objects_[i];
    const double yaw = 2.0 * M_PI * unit(rng);
    std::vector<int> on_shelf;
    for (int j = 0; j < static_cast<int>(objects_.size()); ++j) {
      if (where(d, j) == ObjectPlace::kShelf) on_shelf.push_back(j);
    }
    double x, y, gap = std::max(config_.min_gap, kTouchGap);
    if (!on_shelf.empty() && unit(rng) < config_.touch_probability) {
      gap = kTouchGap;
      // against a neighbour, on a random side
      const int j =
          on_shelf[static_cast<std::size_t>(unit(rng) * on_shelf.size()) % on_shelf.size()];
      const double a = 2.0 * M_PI * unit(rng);
      const double r = o.radius + objects_[j].radius + kTouchGap + 0.002;
      x = d->xpos[3 * objects_[j].body] + r * std::cos(a);
      y = d->xpos[3 * objects_[j].body + 1] + r * std::sin(a);
    } else {
      x = config_.region_x[0] + unit(rng) * (config_.region_x[1] - config_.region_x[0]);
      y = config_.region_y[0] + unit(rng) * (config_.region_y[1] - config_.region_y[0]);
    }
    if (x < config_.region_x[0] || x > config_.region_x[1] || y < config_.region_y[0] ||
        y > config_.region_y[1] || !free_spot(d, i, x, y, gap)) {
      continue;
    }
    put(m, d, i, x, y, yaw);
    objects_[i].failures = 0;
    ++added;
  }
  return added;
}

}  // namespace rg

namespace rg {

ModelPtr build_clutter_model(const Scenario& s, std::vector<ModelFileEntry>* files_read) {
  ModelPtr m = build_model(s.model.scene, clutter_pool(s.clutter), s.model.timestep, "",
                           s.scene.surface_friction, files_read, scene_key_label(s.model));
  // a shelf of objects touching each other, and the rest parked on the floor, need more contact
  // and constraint rows than MuJoCo sizes for by default
  m->nconmax = std::max(m->nconmax, 1500);
  m->njmax = std::max(m->njmax, 6000);
  return m;
}

}  // namespace rg
