#include "inpipe/export/export.hpp"

#include <fstream>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/export/description.hpp"
#include "inpipe/export/mesh_files.hpp"
#include "inpipe/export/mjcf.hpp"
#include "inpipe/export/urdf.hpp"

namespace inpipe::exporter {

namespace fs = std::filesystem;

namespace {

constexpr double kMetresPerInch = 0.0254;
// The wall boxes' thickness (m): assumed; only their inner faces matter, thick enough that a wheel
// pressed a few mm into MuJoCo's soft contact stays on the inner face.
constexpr double kWallBoxThickness_m = 0.01;

bool has_stance(const config::Scenario& sc) {
  try {
    sim::build_assets(sc);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream f(file, std::ios::binary);
  f << text;
  f.close();
  if (!f) throw InputError(file.string(), "--out", "cannot write the file");
}

}  // namespace

Format parse_format(const std::string& text) {
  if (text == "mjcf") return Format::mjcf;
  if (text == "urdf") return Format::urdf;
  throw InputError("<command line>", "FORMAT", "\"" + text + "\" is not allowed; allowed: mjcf, urdf");
}

config::Scenario export_scenario(const std::string& robot_file, const std::optional<std::string>& scenario_file,
                                 const std::optional<double>& pipe_in) {
  config::Scenario sc = scenario_file ? config::load_scenario_file(*scenario_file) : config::default_scenario();
  sc.robot = config::load_robot_file(robot_file);
  sc.robot_file = robot_file;
  // The description (export/description.hpp) is the paper's ring of three arms.
  if (!sc.robot.topology.is_paper())
    throw InputError(robot_file, "topology",
                     "arms_per_ring " + std::to_string(sc.robot.topology.arms_per_ring) + ", rings " +
                         std::to_string(sc.robot.topology.rings) +
                         ": the export writes the paper's topology only (arms_per_ring 3, rings 1)");
  if (scenario_file) {
    if (pipe_in) throw InputError("<command line>", "--pipe-in", "only without a scenario (the scenario gives the pipe)");
    return sc;
  }
  sc.name = sc.robot.name;
  if (pipe_in) {
    if (!(*pipe_in >= 9.0 && *pipe_in <= 22.0))
      throw InputError("<command line>", "--pipe-in", "expected an inner diameter in inches in [9, 22], got " + message_number(*pipe_in));
    sc.pipe.inner_diameter_m = *pipe_in * kMetresPerInch;
    return sc;
  }
  if (has_stance(sc)) return sc;
  for (int inches = 9; inches <= 22; ++inches) {
    sc.pipe.inner_diameter_m = inches * kMetresPerInch;
    if (has_stance(sc)) return sc;
  }
  throw InputError(robot_file, "arm.modules", "no arm module of this robot spans a straight pipe of 9 to 22 in");
}

Exported write_export(Format format, const sim::Assets& a, bool with_scene, const fs::path& out, const std::string& source) {
  const RobotDescription d = describe_robot(a);
  Exported e;
  MjcfScene scene;
  if (with_scene) {
    std::error_code ec;
    fs::create_directories(out / "meshes", ec);
    if (ec) throw InputError((out / "meshes").string(), "--out", "cannot create the directory: " + ec.message());
    for (const SceneMesh& m : scene_meshes(a)) {
      const std::string rel = "meshes/" + m.name + ".stl";
      write_binary_stl(m.mesh_W, out / rel, "inpipe " + m.kind + " " + m.name + " (world frame, m)");
      e.mesh_files.push_back(out / rel);
      scene.meshes.push_back({m.name, m.kind, rel});
    }
    if (format == Format::mjcf) scene.boxes = straight_wall_boxes(a, kWallBoxThickness_m);
    e.collision_boxes = scene.boxes.size();
  }
  if (format == Format::mjcf) {
    e.model_file = out / (d.name + ".xml");
    write_text(e.model_file, mjcf_text(d, source, with_scene ? &scene : nullptr));
  } else {
    e.model_file = out / (d.name + ".urdf");
    write_text(e.model_file, urdf_text(d, source, with_scene ? &scene.meshes : nullptr));
  }
  return e;
}

}  // namespace inpipe::exporter
