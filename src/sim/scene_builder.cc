#include "sim/scene_builder.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "core/error.h"
#include "core/input_file.h"
#include "sim/data_paths.h"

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

// MuJoCo 2.2.2 resolves every <include> relative to the root file's directory, and looks a
// file up in the VFS by its name without directories. So the composed root document and every
// file it may include (models/*.xml, models/objects/*.xml and the scene) go into one VFS by
// base name, and relative include paths resolve however deep the including file sits.
ModelPtr load_from_vfs(const std::string& top_xml, const std::string& scene_path,
                       const std::vector<std::pair<std::string, std::string>>& aliases) {
  namespace fs = std::filesystem;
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
  // (mj_addFileVFS of 2.2.2 ignores its directory argument, so files are copied in by hand)
  auto add_text = [&](const std::string& name, const std::string& text, const std::string& from) {
    const int r = mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size()));
    if (r == 2) {
      throw ConfigError(from + ": another model file has the same name '" + name +
                        "'; model file names must be unique");
    }
    RG_CHECK(r == 0, "the MuJoCo VFS is full");
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], text.data(), text.size());
  };
  auto add_file = [&](const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw ConfigError(file.string() + ": cannot read model file");
    std::ostringstream text;
    text << in.rdbuf();
    add_text(file.filename().string(), text.str(), file.string());
  };
  const fs::path models = fs::path(data_root()) / "models";
  for (const fs::path& dir : {models, models / "objects"}) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() == ".xml") add_file(entry.path());
    }
  }
  if (mj_findFileVFS(vfs.get(), fs::path(scene_path).filename().c_str()) < 0) {
    add_text(fs::path(scene_path).filename().string(), read_input_file(scene_path, "model.scene"),
             scene_path);
  }
  // MuJoCo 2.2.2 includes a file once per model: further copies of an object get a copy of its
  // file under another name
  for (const auto& [alias, kind] : aliases) {
    std::ifstream in(models / "objects" / (kind + ".xml"), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    add_text(alias, text.str(), kind);
  }
  const char* name = "reflexgrasp_scene.xml";
  add_text(name, top_xml, scene_path);
  char error[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof(error));
  vfs.reset();
  if (!m) throw ConfigError(scene_path + ": MuJoCo cannot load the model: " + one_line(error));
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
  });
}

ModelPtr build_model(const std::string& scene_path, const std::vector<ObjectSpec>& objects,
                     double timestep, const std::string& extra_worldbody, double surface_friction) {
  namespace fs = std::filesystem;
  const std::string scene = resolve_data_path(scene_path, "model.scene");
  // the name is spliced into the generated XML: no character that would end or escape it
  if (fs::path(scene).filename().string().find_first_of("\"'<>&") != std::string::npos) {
    throw ConfigError("model.scene " + printable(scene_path, 200) +
                      ": a file name with a quote, <, > or & cannot be included; fix: rename the "
                      "file");
  }
  std::ostringstream xml;
  xml << "<mujoco model=\"reflexgrasp\">\n  <include file=\"" << fs::path(scene).filename().string()
      << "\"/>\n";
  xml << "  <option timestep=\"" << timestep << "\"/>\n  <worldbody>\n";
  std::vector<std::pair<std::string, std::string>> aliases;
  std::map<std::string, int> copies;
  for (const auto& o : objects) {
    resolve_data_path("models/objects/" + o.kind + ".xml", "object.kind");  // exists?
    const int copy = copies[o.kind]++;
    std::string file = o.kind + ".xml";
    if (copy > 0) {
      file = o.kind + "__copy" + std::to_string(copy) + ".xml";
      aliases.emplace_back(file, o.kind);
    }
    xml << "    <body name=\"" << o.name << "\">\n      <freejoint name=\"" << o.name
        << "_free\"/>\n      <include file=\"" << file << "\"/>\n    </body>\n";
  }
  xml << extra_worldbody << "  </worldbody>\n</mujoco>\n";
  ModelPtr m = load_from_vfs(xml.str(), scene, aliases);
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

ModelPtr build_model(const Scenario& s) {
  ObjectSpec object{"object", s.object.kind, s.object.scale, s.object.mass, s.object.friction};
  return build_model(s.model.scene, {object}, s.model.timestep, "", s.scene.surface_friction);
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

ModelPtr load_model_file(const std::string& path) {
  install_mujoco_handlers();
  const std::string file = resolve_data_path(path, "--model");
  read_input_file(file, "--model");  // a regular file of bounded size, before MuJoCo reads it
  char error[1024] = "";
  mjModel* m = mj_loadXML(file.c_str(), nullptr, error, sizeof(error));
  if (!m) throw ConfigError(file + ": MuJoCo cannot load the model: " + one_line(error));
  return ModelPtr(m);
}

}  // namespace rg
