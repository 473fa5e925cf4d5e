#include "sim/scene_builder.h"

#include <algorithm>
#include <mutex>
#include <sstream>

#include "core/error.h"
#include "sim/contact_prefilter.h"
#include "sim/model_files.h"

namespace rg {
namespace {

// MuJoCo's load errors span lines ("Error: ...\nElement 'x', line 3\n"): one line for the CLI,
// the file and line it names kept.
std::string one_line(const std::string& text) {
  std::string out;
  bool space = false, line_break = false;
  for (char c : text) {
    if (c == '\n' || c == '\r' || c == '\t' || c == ' ') {
      space = !out.empty();
      line_break = line_break || c == '\n';
      continue;
    }
    if (space) out += line_break && out.back() != '.' && out.back() != ':' ? "; " : " ";
    space = line_break = false;
    out += c;
  }
  return printable(out, 400);
}

void on_mujoco_warning(const char*) {}  // counted in mjData::warning; reported per trial
void on_mujoco_error(const char* msg) { throw std::runtime_error(std::string("MuJoCo: ") + msg); }

// Compiles the set's document `root` from a MuJoCo VFS that holds exactly the set's files
// (sim/model_files.h: the one resolution rule); `what` names the model in an error.
ModelPtr load_from_vfs(const ModelFileSet& files, const std::string& root,
                       const std::string& what) {
  install_mujoco_handlers();
  // the VFS owns a copy of every file it holds: freed on every path out, a throw included
  struct VfsDeleter {
    void operator()(mjVFS* v) const {
      mj_deleteVFS(v);
      delete v;
    }
  };
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  files.fill_vfs(vfs.get());
  char error[1024] = "";
  mjModel* m = mj_loadXML(root.c_str(), vfs.get(), error, sizeof(error));
  vfs.reset();
  if (!m) {
    throw ConfigError(what +
                      ": MuJoCo cannot load the model: " + one_line(files.with_paths(error)));
  }
  return ModelPtr(m);
}

// The support surfaces are the world body's geoms of priority 2 (models/README.md): their
// friction, not the object's, is the pair's.
void set_surface_friction(mjModel* m, double friction) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0 && m->geom_priority[g] == 2) m->geom_friction[3 * g] = friction;
  }
}

void scale_object(mjModel* m, int body, const ObjectSpec& spec) {
  const double s = spec.scale;
  double mass_ratio = s * s * s;
  if (spec.mass > 0) mass_ratio = spec.mass / m->body_mass[body];
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body) continue;
    for (int i = 0; i < 3; ++i) {
      m->geom_size[3 * g + i] *= s;
      m->geom_pos[3 * g + i] *= s;
    }
    m->geom_rbound[g] *= s;
    if (spec.friction > 0) m->geom_friction[3 * g] = spec.friction;
  }
  for (int i = 0; i < 3; ++i) {
    m->body_ipos[3 * body + i] *= s;
    // inertia scales with mass times length squared
    m->body_inertia[3 * body + i] *= mass_ratio * s * s;
  }
  m->body_mass[body] *= mass_ratio;
}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = on_mujoco_warning;
    mju_user_error = on_mujoco_error;
    // the same contacts for fewer narrowphase calls (sim/contact_prefilter.h)
    install_contact_prefilter();
  });
}

ModelPtr build_model(const std::string& scene_path, const std::vector<ObjectSpec>& objects,
                     double timestep, const std::string& extra_worldbody, double surface_friction,
                     std::vector<ModelFileEntry>* files_read, const std::string& scene_key) {
  const std::string scene = resolve_model_path(scene_path, scene_key);
  ModelFileSet files;
  const std::string scene_name = files.add(scene, scene_key);
  std::ostringstream xml;
  xml << "<mujoco model=\"reflexgrasp\">\n  <include file=\"" << scene_name << "\"/>\n";
  xml << "  <option timestep=\"" << timestep << "\"/>\n  <worldbody>\n";
  for (const auto& o : objects) {
    if (o.kind.empty() || o.kind.find_first_of("/\\") != std::string::npos || o.kind[0] == '.') {
      throw ConfigError("object.kind: '" + printable(o.kind) +
                        "' is not an object kind; fix: a file name of models/objects/ without "
                        ".xml (apple, bowl, can, coffee, cup)");
    }
    // every copy its own VFS name: MuJoCo 2.2.2 includes a file once per model
    const std::string file = files.add_copy(
        resolve_model_path("models/objects/" + o.kind + ".xml", "object.kind"), "object.kind");
    xml << "    <body name=\"" << o.name << "\">\n      <freejoint name=\"" << o.name
        << "_free\"/>\n      <include file=\"" << file << "\"/>\n    </body>\n";
  }
  xml << extra_worldbody << "  </worldbody>\n</mujoco>\n";
  const char* root = "reflexgrasp_scene.xml";  // no file's VFS name ("f<N>_...")
  files.add_text(root, xml.str());
  ModelPtr m = load_from_vfs(files, root, printable(scene_path, 200));
  if (files_read) *files_read = files.files();
  for (const auto& o : objects) {
    const int body = mj_name2id(m.get(), mjOBJ_BODY, o.name.c_str());
    RG_CHECK(body >= 0, "object body missing after compile");
    scale_object(m.get(), body, o);
  }
  // ToF and fingertip sensing is synthesized by the backend at the sensor rate; MuJoCo's own
  // sensors (kept in the MJCF for the viewer) would cost a ray cast per step.
  m->opt.disableflags |= mjDSBL_SENSOR;
  if (surface_friction > 0) set_surface_friction(m.get(), surface_friction);
  // recompute the constants that depend on masses (invweight, dof_M0) after the edits
  DataPtr d(mj_makeData(m.get()));
  mj_setConst(m.get(), d.get());
  return m;
}

ModelPtr build_model(const Scenario& s, std::vector<ModelFileEntry>* files_read) {
  ObjectSpec object{"object", s.object.kind, s.object.scale, s.object.mass, s.object.friction};
  return build_model(s.model.scene, {object}, s.model.timestep, "", s.scene.surface_friction,
                     files_read, scene_key_label(s.model));
}

double object_bottom_depth(const mjModel* m, int body_id) {
  double depth = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body_id) continue;
    const mjtNum* size = m->geom_size + 3 * g;
    double half_z = m->geom_rbound[g];  // conservative for rotated shapes
    switch (m->geom_type[g]) {
      case mjGEOM_SPHERE:
        half_z = size[0];
        break;
      case mjGEOM_CAPSULE:
        half_z = size[1] + size[0];
        break;
      case mjGEOM_CYLINDER:
        half_z = size[1];
        break;
      case mjGEOM_ELLIPSOID:
      case mjGEOM_BOX: {
        // the z extent of the oriented box/ellipsoid: sum of |R_zj| * half size j
        mjtNum mat[9];
        mju_quat2Mat(mat, m->geom_quat + 4 * g);
        half_z = 0;
        for (int j = 0; j < 3; ++j) half_z += std::abs(mat[6 + j]) * size[j];
        break;
      }
      default:
        break;
    }
    depth = std::max(depth, half_z - m->geom_pos[3 * g + 2]);
  }
  return depth;
}

ModelPtr load_model_file(const std::string& path, std::vector<ModelFileEntry>* files_read) {
  ModelFileSet files;
  const std::string root = files.add(resolve_model_path(path, "--model"), "--model");
  ModelPtr m = load_from_vfs(files, root, printable(path, 200));
  if (files_read) *files_read = files.files();
  return m;
}

}  // namespace rg
