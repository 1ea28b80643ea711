#pragma once
// `inpipe export mjcf|urdf ROBOT.yaml [SCENARIO.yaml] --out DIR`: the robot file (and the scene of a
// scenario) written for another simulator. DIR receives <robot name>.xml (MJCF) or .urdf and, with
// a scenario, meshes/*.stl that the model file references by relative path.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "inpipe/config/scenario.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::exporter {

enum class Format { mjcf, urdf };
// "mjcf" / "urdf"; InputError (file "<command line>", key "FORMAT") otherwise.
Format parse_format(const std::string& text);

// The scenario an export is made from: the robot of robot_file in
//   - scenario_file's scenario (its own robot replaced by robot_file's), or
//   - without one, the embedded default scenario (a straight horizontal pipe) with that robot, in
//     a pipe of pipe_in inches when given; else the default's 14 in when the robot spans it, else
//     the smallest whole-inch bore in 9..22 in that one of its arm modules spans (the 9 in variant:
//     9 in). The stance, and so the arms' reference angles, depend on the pipe.
// Errors are InputErrors naming the file and key (a robot that spans no pipe names robot.arm_module).
config::Scenario export_scenario(const std::string& robot_file, const std::optional<std::string>& scenario_file,
                                 const std::optional<double>& pipe_in);

struct Exported {
  std::filesystem::path model_file;
  std::vector<std::filesystem::path> mesh_files;
  std::size_t collision_boxes = 0;  // MJCF: the straight legs' wall boxes
};

// Writes the model (and with with_scene the meshes) into out_dir, which must exist. `source` is
// named in the file's header comment.
Exported write_export(Format format, const sim::Assets& assets, bool with_scene, const std::filesystem::path& out_dir,
                      const std::string& source);

}  // namespace inpipe::exporter
