#include "inpipe/network/straight_pipe.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"

namespace inpipe::network {
namespace {

struct Problem {
  const char* field;
  std::string what_is_allowed;
};

// Numbers in messages.
std::string num(double value) { return message_number(value); }

// The first bad field of spec, if any. Comparisons are written so that NaN fails them.
std::optional<Problem> first_problem(const StraightPipeSpec& spec) {
  const double d = spec.inner_diameter_m;
  if (!(d >= kMinInnerDiameter_m && d <= kMaxInnerDiameter_m)) {
    return Problem{"inner_diameter_m", "inner diameter must be in [9, 22] in = [0.2286, 0.5588] m, got " +
                                           num(d) + " m = " + num(d / kInch_m) + " in"};
  }
  if (!(spec.length_m > 0.0 && spec.length_m <= kMaxLength_m)) {
    return Problem{"length_m", "length must be in (0, 1000] m, got " + num(spec.length_m) + " m"};
  }
  if (!(spec.inclination_rad >= 0.0 && spec.inclination_rad <= M_PI / 2.0)) {
    return Problem{"inclination_rad",
                   "inclination must be in [0, 90] deg = [0, pi/2] rad (0 = horizontal, 90 = vertical "
                   "riser), got " + num(spec.inclination_rad * 180.0 / M_PI) + " deg"};
  }
  if (!spec.origin_W.allFinite()) {
    return Problem{"origin_W", "origin must be a finite point, m"};
  }
  if (!(spec.segments_around >= 16 && spec.segments_around <= 1024)) {
    return Problem{"segments_around",
                   "segments around must be in [16, 1024], got " + std::to_string(spec.segments_around)};
  }
  // A straight tube is exact along its axis whatever the ring spacing; long triangles cost fewer
  // collision tests (docs/performance.md). The limit keeps triangles within a sane aspect ratio.
  const double max_spacing = 2.0 * d;
  if (!(spec.ring_spacing_m > 0.0 && spec.ring_spacing_m <= max_spacing)) {
    return Problem{"ring_spacing_m", "ring spacing must be in (0, 2 x inner diameter] = (0, " + num(max_spacing) +
                                         "] m, got " + num(spec.ring_spacing_m) + " m"};
  }
  return std::nullopt;
}

}  // namespace

void validate(const StraightPipeSpec& spec, const std::string& file, const std::string& key_prefix) {
  if (const auto problem = first_problem(spec)) {
    const std::string key = key_prefix.empty() ? problem->field : key_prefix + "." + problem->field;
    throw InputError(file, key, problem->what_is_allowed);
  }
}

CompiledStraightPipe::CompiledStraightPipe(const StraightPipeSpec& spec) : spec_(spec) {
  check(!first_problem(spec).has_value(), "CompiledStraightPipe: spec was not validated");
  R_WP_ = Eigen::AngleAxisd(spec.inclination_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  axis_W_ = R_WP_.col(0);
}

double CompiledStraightPipe::radius_at(double s) const {
  check(s >= 0.0 && s <= spec_.length_m, "radius_at: s outside [0, L]");
  return spec_.inner_diameter_m / 2.0;
}

Eigen::Isometry3d CompiledStraightPipe::frame_at(double s) const {
  check(s >= 0.0 && s <= spec_.length_m, "frame_at: s outside [0, L]");
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  X_WP.linear() = R_WP_;
  X_WP.translation() = spec_.origin_W + s * axis_W_;
  return X_WP;
}

double CompiledStraightPipe::nearest_s(const Eigen::Vector3d& point_W) const {
  return std::clamp(axis_W_.dot(point_W - spec_.origin_W), 0.0, spec_.length_m);
}

Eigen::Vector3d CompiledStraightPipe::to_pipe_frame(const Eigen::Vector3d& point_W) const {
  return R_WP_.transpose() * (point_W - spec_.origin_W);
}

}  // namespace inpipe::network
