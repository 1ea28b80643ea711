#pragma once
// The paper's static analysis of an arm (Sec. III-A: eq. 1-5 and Fig. 4) and its rescue-motor
// sizing (Sec. III-B), computed from a robot file's parameters and set next to the paper's own
// figures. `inpipe statics` prints this report.
//
// Units: as the paper reports them and as each name says (deg, N, N/mm, N mm).
#include <optional>
#include <string>
#include <vector>

#include "inpipe/robot/params.hpp"

namespace inpipe::analysis {

// The paper's own figures: the only numbers in this report typed in from the paper.
struct PaperStatics {
  double stiffness_N_per_mm = 3.0;      // Sec. III-A: "We chose the stiffness to be 3 N/mm"
  double theta_lo_deg = 20.0;           // Sec. III-A: "... the range of angle theta to be between
  double theta_hi_deg = 66.0;           //   20 deg and 66 deg" (at 3 N/mm)
  double required_moment_Nmm = 2200.0;  // Sec. III-A: maximum spring moment "around 2200 N.mm"
  double rescue_capacity_Nmm = 2316.6;  // Sec. III-B: 8.58 N.mm x 270:1 "maximum torque capacity
                                        //   of 2316.6 N.mm"
};
inline constexpr PaperStatics kPaperStatics{};

// One arm angle: eq. (3) spring force, eq. (1) spring moment about O, eq. (4) wall-press force.
struct StaticsPoint {
  double theta_deg = 0.0;          // angle between the radial direction and the spring
  double beta_deg = 0.0;           // angle between the arm and the robot's axis
  double spring_force_N = 0.0;
  double spring_moment_Nmm = 0.0;  // F t cos(theta)
  double normal_force_N = 0.0;     // eq. (4), W_arm added as printed
};

// Largest theta at which eq. (5)'s contact condition F_N > W_total holds, for one stiffness.
struct SweepPoint {
  double stiffness_N_per_mm = 0.0;
  double theta_max_deg = 0.0;
};

struct StaticsReport {
  std::string robot_name;
  double stiffness_N_per_mm = 0.0;  // the file's, or the override
  bool stiffness_overridden = false;
  double t_mm = 0.0, a_mm = 0.0;
  double arm_theta_min_deg = 0.0, arm_theta_max_deg = 0.0;  // the file's arm range (joint stops)
  double arm_weight_N = 0.0;    // W_arm of eq. (4): arm mass x g
  double total_weight_N = 0.0;  // W_total of eq. (5): body + 3 x (arm + wheel), x g

  std::vector<StaticsPoint> curve;  // the arm's range in 1 deg steps of theta (ends included)

  // Eq. (5) interval of theta with F_N > W_total. F_N grows without bound as the arm rises toward
  // radial, so the lower end is where eq. (3)-(4) stop having a solution, theta = atan(t/a)
  // (beta = 90 deg; open end); only the upper end is a contact limit.
  double theta_range_lo_deg = 0.0, theta_range_hi_deg = 0.0;
  // The W_total for which eq. (5) would put the upper end at the paper's theta_hi_deg: F_N there.
  double weight_for_paper_theta_hi_N = 0.0;
  std::vector<SweepPoint> stiffness_sweep;  // Fig. 4: 1 to 6 N/mm in 0.5 N/mm steps

  // Spring moment about O over the arm's range (eq. 1 as printed: lever t cos theta).
  double max_spring_moment_Nmm = 0.0, max_spring_moment_theta_deg = 0.0;
  double spring_moment_bound_Nmm = 0.0;  // k (t + a - L_rest) t: no arm angle can exceed it
  // Alternative reading, not used by the testbed: lever a instead of t (F a cos theta), the
  // geometric reading closest to the paper's 2200 N mm.
  double alternative_max_moment_Nmm = 0.0, alternative_max_moment_theta_deg = 0.0;

  // Rescue motor at the gearhead output: nominal x ratio (the paper's way), and x efficiency.
  double rescue_motor_capacity_Nmm = 0.0;
  double rescue_motor_efficiency = 0.0;
  double rescue_motor_capacity_with_efficiency_Nmm = 0.0;
};

// The report for the robot's spring, or for stiffness_N_per_mm instead of the file's stiffness.
// Throws std::invalid_argument unless the stiffness used is finite and > 0.
StaticsReport compute_statics(const robot::RobotParams& robot, std::optional<double> stiffness_N_per_mm = {});

// The report as one JSON object: "curve" [{theta_deg, beta_deg, spring_force_N,
// spring_moment_Nmm, normal_force_N}], "theta_range_deg" [lo, hi], "max_spring_moment_Nmm",
// "rescue_motor_capacity_Nmm", "stiffness_sweep" [{stiffness_N_per_mm, theta_max_deg}], "paper"
// {stiffness_N_per_mm, theta_range_deg, required_moment_Nmm, rescue_motor_capacity_Nmm}, and the
// rest of StaticsReport: robot, stiffness_N_per_mm, stiffness_overridden, t_mm, a_mm,
// arm_range_deg, arm_weight_N, total_weight_N, weight_for_paper_theta_hi_N,
// max_spring_moment_theta_deg, spring_moment_bound_Nmm, rescue_motor_efficiency,
// rescue_motor_capacity_with_efficiency_Nmm, "alternative_reading" {description,
// max_spring_moment_Nmm, theta_deg, used_by_testbed}, testbed_uses.
std::string statics_json(const StaticsReport& r);
// A table for a terminal: each derived figure next to the paper's.
std::string statics_table(const StaticsReport& r);
// Writes statics_normal_force.png (F_N and W_total against theta) and statics_fig4.png (theta_max
// against k) into dir, with their data and gnuplot scripts. Throws as plot.hpp's run_gnuplot.
void write_statics_plots(const StaticsReport& r, const std::string& dir);

}  // namespace inpipe::analysis
