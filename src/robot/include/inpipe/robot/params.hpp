#pragma once
// The robot's parameters, validated and in SI units. Loaded from robots/*.yaml by the config
// module, where every value carries its unit and its provenance (paper / inferred / assumed).
// The model is never modified after loading; per-run state lives elsewhere.
#include <string>
#include <vector>

namespace inpipe::robot {

// Where a number came from, as the robot file states it. `designed`: chosen by a design study
// (src/design; the note names the study and the result), never the paper's value.
enum class Source { paper, inferred, assumed, designed };

struct Provenance {
  std::string key;      // dotted key path in the robot file
  double value = 0.0;   // value as written, in `unit`
  std::string unit;     // unit as written in the file
  Source source = Source::assumed;
  std::string note;     // equation / section, how it was inferred, or why it was assumed
};

struct GearMotor {
  double gear_ratio = 0.0;
  double gearbox_efficiency = 1.0;
  double torque_constant_Nm_per_A = 0.0;   // motor shaft
  double no_load_current_A = 0.0;
  double stall_torque_Nm = 0.0;            // output shaft
  double no_load_speed_rad_s = 0.0;        // output shaft
  double max_continuous_torque_Nm = 0.0;   // output shaft
  // The electrical constants, optional in the robot file (all three or none; 0 = not stated).
  // When stated, the loader checks the constants above against them (robot::motor_consistency).
  double supply_voltage_V = 0.0;
  double terminal_resistance_ohm = 0.0;
  double speed_constant_rad_s_per_V = 0.0;  // motor shaft
};

struct ArmModule {
  std::string name;
  double pivot_radius_m = 0.0;  // distance from the robot's axis to the arm pivot O
};

// How the arm modules are arranged. The paper's robot: one ring of three arms at 120 deg (Sec. II).
// Anything else is a topology beyond the paper (a robot file's `topology:` block, provenance
// designed or assumed): the physics builds it, but the stabilizer (eq. 6-23), the V stance and the
// rescue machine are derived for the paper's ring alone, so the full controller stack refuses it and
// only the passive drive runs it (sim/passive_drive.hpp; docs/design-study.md, "Topologies").
// Ring 1 is the paper's ring (its arm k at mu = k 360 deg / arms_per_ring, pivots at
// arm.pivot_axial_offset); ring 2 has the same arms, its pivots ring_spacing_m behind ring 1's and
// its arm k at mu = k 360 deg / arms_per_ring + ring_roll_offset_rad.
struct Topology {
  int arms_per_ring = 3;
  int rings = 1;
  double ring_spacing_m = 0.0;
  double ring_roll_offset_rad = 0.0;
  bool is_paper() const { return arms_per_ring == 3 && rings == 1; }
  int arms() const { return arms_per_ring * rings; }
};

struct RobotParams {
  std::string name;
  Topology topology;

  // Central processor (the multibody base): a cylinder with hemispherical ends (eq. 14).
  double body_mass_kg = 0.0;
  double body_radius_m = 0.0;
  double body_length_m = 0.0;        // overall, tip to tip
  double body_friction = 0.0;        // Bullet coefficient (combined as a product with the wall's)

  // Arm module (one per mu_i = 0, 120, 240 deg; eq. 20).
  double arm_length_m = 0.0;         // a = OB: pivot to wheel axle (eq. 1)
  double arm_mass_kg = 0.0;          // arm + wheel-motor stator
  double arm_com_from_pivot_m = 0.0;
  double pivot_axial_offset_m = 0.0; // axial position of the pivots ahead of the body centre
  std::vector<ArmModule> arm_modules;

  // Wall-press spring (eq. 3): stiffness k, OA = t, OB = a; rest length at theta = 0.
  double spring_stiffness_N_per_m = 0.0;
  double spring_t_m = 0.0;
  double spring_a_m = 0.0;
  double theta_min_rad = 0.0;        // joint stop, arm most raised (smallest theta)
  double theta_max_rad = 0.0;        // joint stop, arm most folded (largest theta)
  double arm_damping_Nm_s_per_rad = 0.0;

  // Wheel and its gear motor.
  double wheel_radius_m = 0.0;
  double wheel_mass_kg = 0.0;
  double wheel_friction = 0.0;       // Bullet coefficient (combined as a product with the wall's)
  GearMotor wheel_motor;

  // Self-rescue actuator (Section III-B): gear motor winding a string to the arm's dorsal side.
  GearMotor rescue_motor;
  double rescue_motor_nominal_torque_Nm = 0.0;  // motor shaft, as the paper states (8.58 N mm)
  double spool_radius_m = 0.0;
  double anchor_from_pivot_m = 0.0;
  double anchor_dorsal_offset_m = 0.0;
  double spool_axial_from_pivot_m = 0.0;   // spool exit point S, arm-plane coordinates from O
  double spool_radial_from_pivot_m = 0.0;
  double string_stiffness_N_per_m = 0.0;
  double string_damping_N_s_per_m = 0.0;

  // Flow drag (Section IV-C): two points of the paper, fitted by a quadratic law.
  double drag_speed1_mps = 0.0, drag_force1_N = 0.0;
  double drag_speed2_mps = 0.0, drag_force2_N = 0.0;

  std::vector<Provenance> provenance;  // one entry per parameter, for reports and the resolved file
};

}  // namespace inpipe::robot
