#pragma once
// The shelf of the clutter-clearing study (Sec. V-B): a pool of free objects in the model, some
// on the shelf in seeded random clutter (many touching a neighbour, so they occlude each other
// from the camera), the rest parked out of view on the floor. The refill rule stands in for the
// person who put more objects on the shelf: objects that left the shelf (placed in the bin,
// dropped, or failed too often) are parked, and when few remain the shelf is filled up again.

#include <mujoco/mujoco.h>

#include <random>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/scene_builder.h"

namespace rg {

struct ClutterObject {
  std::string name;  // body name: "<kind>_<k>"
  std::string kind;
  int body = -1;
  double radius = 0.0;      // [m] horizontal footprint radius (from its geoms)
  bool has_upright = true;  // false for a round object (trial/object_upright.h): never fallen
  double bottom = 0.0;      // [m] lowest point below the body origin
  double height = 0.0;      // [m] top to bottom
  int failures = 0;         // failed attempts on it since it was put on the shelf
};

enum class ObjectPlace { kShelf, kBin, kElsewhere, kParked };
const char* to_string(ObjectPlace place);

struct BinGeometry {
  double x = 0.0, y = 0.0;  // [m] centre
  double bottom_z = 0.0;    // [m] surface objects rest on
  double half_size = 0.12;  // [m] inner half width
};

// The shelf board's top surface and extent, world frame [m] (models/scenes/shelf.xml).
struct ShelfGeometry {
  double surface_z = 0.0;  // the board's top (scenario scene.surface_z)
  double front_x = 0.0;    // its front edge, towards the robot: the opening the hand reaches in by
  double back_x = 0.0;
  double half_width = 0.0;  // |y| within this
};

class ClutterScene {
 public:
  // Objects of the pool as they are named in `m` (clutter_pool() below); the bin from the
  // model's site "place_bin", the shelf's extent from its geom "shelf_board". Throws ConfigError
  // when any is missing.
  ClutterScene(const mjModel* m, const ClutterConfig& config, double shelf_z);

  const std::vector<ClutterObject>& objects() const { return objects_; }
  ClutterObject& object(int i) { return objects_[i]; }
  const BinGeometry& bin() const { return bin_; }
  double shelf_z() const { return shelf_.surface_z; }
  const ShelfGeometry& shelf() const { return shelf_; }

  // Where object i is now (from its body position).
  ObjectPlace where(const mjData* d, int i) const;
  int count_on_shelf(const mjData* d) const;
  // Object i stands as it was put (its axis within 30 degrees of vertical).
  bool upright(const mjData* d, int i) const;
  // The pool index of the object whose root body is `body`, or -1.
  int index_of_body(int body) const;

  void park(mjData* d, int i) const;
  void park_all(mjData* d) const;
  // Puts parked objects on the shelf until `config.count` are there; returns how many.
  int fill(const mjModel* m, mjData* d, std::mt19937_64& rng);

 private:
  // no object on the shelf nearer than `gap` [m] (surface to surface) to object i at (x, y)
  bool free_spot(const mjData* d, int i, double x, double y, double gap) const;
  void put(const mjModel* m, mjData* d, int i, double x, double y, double yaw) const;

  const mjModel* m_;
  ClutterConfig config_;
  ShelfGeometry shelf_;
  std::vector<ClutterObject> objects_;
  BinGeometry bin_;
};

// The ObjectSpecs the model is built with: pool_per_kind copies of every kind in config.kinds.
std::vector<ObjectSpec> clutter_pool(const ClutterConfig& config);
std::vector<std::string> clutter_kinds(const ClutterConfig& config);
// The scenario's scene with the whole pool (every object parked until the scene fills the shelf).
// `files_read`: as build_model's.
ModelPtr build_clutter_model(const Scenario& scenario,
                             std::vector<ModelFileEntry>* files_read = nullptr);

}  // namespace rg
