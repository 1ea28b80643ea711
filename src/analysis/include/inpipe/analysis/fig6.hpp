#pragma once
// The paper's Fig. 6 (Sec. IV-C) from the SIMULATION: each wheel motor's steady torque while the
// robot holds station, or drives at a constant speed, against the fitted flow in a straight pipe
// of a given slope. Set next to the estimate of the paper's rigid-body model at the same speed and
// slope (control::trim_wheel_torques, the stabilizer's trim) and, for the four cases the paper
// states, the paper's figure. Each case also says whether the wall press and the wheel friction
// can carry the traction the case needs. `inpipe torques` prints this report.
//
// Units: SI as the names say (m/s, N, N m, s); slopes in deg.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "inpipe/config/scenario.hpp"

namespace inpipe::analysis {

// Sec. IV-C, items 1-4: the only numbers of this report typed in from the paper.
struct PaperTorque {
  double speed_mps, slope_deg, torque_Nm;
};
inline constexpr std::array<PaperTorque, 4> kPaperTorques{{
    {0.0, 0.0, 0.11},   // item 1: stopped on a 0 deg slope
    {0.0, 90.0, 0.22},  // item 2: stopped on a 90 deg slope
    {0.3, 0.0, 0.3},    // item 3: 0.3 m/s on a 0 deg slope
    {0.3, 90.0, 0.4},   // item 4: 0.3 m/s on a 90 deg slope
}};
// Sec. IV-C: "we considered the inclination angles of the pipe during motion (0-90 deg)".
inline constexpr double kPaperSlopeMin_deg = 0.0, kPaperSlopeMax_deg = 90.0;

struct TorqueOptions {
  double hold_s = 2.0;  // length of the steady window that is averaged, at the end of each run
  int grid_points = 4;  // per axis of the Fig. 6 grid: speeds (the robot file's drag points,
                        // 0 to 0.3 m/s) x slopes (0 to 90 deg); at least 2
};

struct TorqueCase {
  double speed_mps = 0.0;  // 0: holds station at a zero speed reference
  double slope_deg = 0.0;
  double drag_N = 0.0;     // the fitted flow's drag at speed_mps (the case's condition)

  // Mean over the window; wheel 1 is the upper one. NaN (JSON null) when the robot failed before
  // it reached its reference speed: no steady torque to measure.
  std::array<double, 3> sim_torque_per_wheel_Nm{};
  double sim_torque_Nm = 0.0;  // mean of the three
  std::array<double, 3> model_torque_per_wheel_Nm{};
  double model_torque_Nm = 0.0;                     // mean of the three trim torques
  std::optional<double> paper_torque_Nm;            // for the four cases of Sec. IV-C

  double traction_needed_N = 0.0;     // drag + m g sin(slope): what the wheels must carry
  double wheel_normal_force_N = 0.0;  // sum over the three wheels, mean over the window
  double friction_needed = 0.0;       // traction_needed / wheel_normal_force
  double friction_assumed = 0.0;      // wheel friction x wall friction (Bullet's combination)
  // The same with the wall press of the paper's statics, as the rigid-body model holds it (eq. 4
  // for the upper wheel, plus the radial weight for the lower ones): no traction term, so no
  // self-energizing of the trailing arms (docs/physics-findings.md, section 4).
  double model_normal_force_N = 0.0;
  double friction_needed_model = 0.0;
  // Each wheel's |friction force| / (friction_assumed x normal force), mean over the window's
  // samples in contact: 1 is the sliding limit. The lower wheels also carry circumferential
  // friction (docs/physics-findings.md, section 3), so this exceeds friction_needed / assumed.
  std::array<double, 3> wheel_friction_use{};

  double mean_speed_mps = 0.0;  // over the window
  // The window: the last hold_s of the run at its full speed reference (or of the whole run if it
  // never got there), ending where the run ends or, when the monitor ended the run, where a wheel
  // lost its grip for good (its rim more than 0.1 m/s off the body's speed from then on).
  double window_from_s = 0.0, window_to_s = 0.0;
  bool reached_reference = false;
  std::optional<double> grip_lost_s;  // when a wheel lost its grip for good, if one did
  int grip_lost_wheel = 0;            // which (1..3; 0 = none)
  // holding (stopped, and it stayed put), tracking (moving, at the reference speed), slipping
  // (ran to the end but lost its grip or its reference speed), or the run's own outcome when the
  // monitor ended it early (unstable, lost_contact, stuck, physics_fault).
  std::string outcome;
  std::string outcome_detail;
};

struct TorqueReport {
  double pipe_diameter_m = 0.0;
  double flow_speed_mps = 0.0;
  std::string flow_direction;  // against / with the robot's travel
  double hold_s = 0.0;
  std::vector<double> grid_speeds_mps, grid_slopes_deg;
  std::vector<TorqueCase> cases;  // the paper's four, in kPaperTorques order
  std::vector<TorqueCase> grid;   // speed-major
};

// The scenario of one case, made from base (the pipe, flow, robot and sim settings are kept):
// stopped: settle (zero speed reference) for monitor.transient_s + hold_s, which is also the
// timeout; moving: settle start.settle_s, then drive for max(transient, ramp) + hold_s in a pipe
// long enough that the goal distance and the pipe's end are never reached.
config::Scenario torque_scenario(const config::Scenario& base, double speed_mps, double slope_deg, double hold_s);

// Runs one case and measures it over the last hold_s of the run.
TorqueCase run_torque_case(const config::Scenario& base, double speed_mps, double slope_deg, double hold_s);

// The grid and the paper's four cases (shared runs where they coincide), on all cores.
TorqueReport compute_torques(const config::Scenario& base, const TorqueOptions& options);

// {"cases": [...], "grid": [...], ...}; each case has speed_mps, slope_deg, drag_N, sim_torque_Nm,
// sim_torque_per_wheel_Nm, model_torque_Nm, model_torque_per_wheel_Nm, paper_torque_Nm (null off
// the paper's cases), friction_needed, friction_assumed, outcome and the rest of TorqueCase.
std::string torques_json(const TorqueReport& r);
// Tables for a terminal, with the findings spelled out.
std::string torques_table(const TorqueReport& r);
// Writes torques_fig6.png (mean simulated torque against drag, one line per slope, with the model
// dashed and the paper's points) into dir, with its data and gnuplot script.
void write_torques_plots(const TorqueReport& r, const std::string& dir);

}  // namespace inpipe::analysis
