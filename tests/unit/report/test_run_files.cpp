// trajectory.csv (report/run_files.hpp): the header the file format promises (the columns and
// their order, as viewers and scripts read them) and one row formatted from a sample set by hand.
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "inpipe/report/run_files.hpp"

namespace inpipe::report {
namespace {

// The format's header, written out column by column.
const char* const kHeader =
    "tick,t_s,phase,s_m,speed_mps,speed_ref_mps,roll_deg,pitch_deg,yaw_deg,pitch_rate_deg_s,yaw_rate_deg_s,"
    "offset_y_mm,offset_z_mm,"
    "beta1_deg,wheel1_rate_rad_s,wheel1_torque_Nm,wheel1_current_A,wheel1_normal_N,wheel1_friction_N,"
    "wheel1_contact,string1_tension_N,"
    "beta2_deg,wheel2_rate_rad_s,wheel2_torque_Nm,wheel2_current_A,wheel2_normal_N,wheel2_friction_N,"
    "wheel2_contact,string2_tension_N,"
    "beta3_deg,wheel3_rate_rad_s,wheel3_torque_Nm,wheel3_current_A,wheel3_normal_N,wheel3_friction_N,"
    "wheel3_contact,string3_tension_N,"
    "wheel_force_x_N,wheel_force_y_N,wheel_force_z_N,drag_N,hull_contact,"
    "rescue_state,rescue_activations,rescue_trigger,"
    "rescue_target1_deg,rescue_target2_deg,rescue_target3_deg,"
    "clearance1_distance_m,clearance1_height_mm,clearance2_distance_m,clearance2_height_mm,"
    "clearance3_distance_m,clearance3_height_mm,"
    "s_est_m,rescue_balancing,slipping_wheels,stall";

TEST(TrajectoryCsv, TheHeaderIsTheFormatsAndTheColumnListMatchesIt) {
  const std::string csv = trajectory_csv(sim::RunResult{});
  EXPECT_EQ(csv, std::string(kHeader) + "\n");
  std::string joined;
  std::set<std::string> names;
  for (const TrajectoryColumn& c : trajectory_columns()) {
    joined += (joined.empty() ? "" : ",") + c.name;
    names.insert(c.name);
    EXPECT_FALSE(c.meaning.empty()) << c.name;
  }
  EXPECT_EQ(joined, kHeader);
  EXPECT_EQ(names.size(), 58u) << "every column named once";
}

TEST(TrajectoryCsv, ARowFromAHandSample) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  sim::Sample s;
  s.tick = 7;
  s.t_s = 0.07;
  s.phase = "drive";
  s.s_m = 1.25;
  s.speed_mps = 0.2;
  s.speed_ref_mps = 0.19;
  s.roll_rad = 0.0;
  s.pitch_rad = 0.5;            // 28.6478898 deg
  s.yaw_rad = -0.25;            // -14.3239449 deg
  s.pitch_rate_rad_s = 1.0;     // 57.2957795 deg/s
  s.yaw_rate_rad_s = 0.0;
  s.offset_y_m = -0.0138;
  s.offset_z_m = 0.001;
  s.beta_rad = {0.5, 0.25, 1.0};  // 28.6478898, 14.3239449, 57.2957795 deg
  s.wheel_rate_rad_s = {3.5, -1.0, 0.0};
  s.wheel_torque_Nm = {0.11, 0.22, 0.3};
  s.wheel_current_A = {1.5, 2.0, 0.0};
  s.normal_force_N = {8.0, 12.5, 0.0};
  s.friction_force_N = {1.0, 2.0, 0.0};
  s.contact = {1, 1, 0};
  s.string_tension_N = {0.0, 4.25, 0.0};
  s.wheel_force_P_N = Eigen::Vector3d(1.0, -2.0, 0.5);
  s.drag_N = -6.3;
  s.hull_contact = 1;
  s.rescue_state = control::RescueStateKind::retract;  // 2
  s.rescue_activations = 3;
  s.rescue_trigger = control::RescueTrigger::predicted;  // 4
  s.rescue_target_beta_rad = {nan, 0.5, nan};            // released strings are written 0
  s.clearance_distance_m = {nan, 0.25, nan};             // nothing reported is written -1
  s.clearance_height_m = {0.0, 0.01, 0.0};
  s.s_est_m = 1.24;
  s.rescue_balancing = 1;
  s.slipping_wheels = 0b101;  // wheels 1 and 3
  s.stall = 1;
  sim::RunResult r;
  r.trajectory.push_back(s);
  const std::string row =
      "7,0.07,drive,1.25,0.2,0.19,0,28.6478898,-14.3239449,57.2957795,0,-13.8,1,"
      "28.6478898,3.5,0.11,1.5,8,1,1,0,"
      "14.3239449,-1,0.22,2,12.5,2,1,4.25,"
      "57.2957795,0,0.3,0,0,0,0,0,"
      "1,-2,0.5,-6.3,1,"
      "2,3,4,"
      "0,28.6478898,0,"
      "-1,0,0.25,10,-1,0,"
      "1.24,1,5,1\n";
  EXPECT_EQ(trajectory_csv(r), std::string(kHeader) + "\n" + row);
}

}  // namespace
}  // namespace inpipe::report
