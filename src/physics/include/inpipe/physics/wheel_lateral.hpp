#pragma once
// How the wall resists a wheel's sideways (axle-direction) slip. No Bullet here: the law itself, so
// that it can be checked on made-up numbers; physics/wheel_creep_solver.* puts it into Bullet.
//
// coulomb (the default, what Bullet does): rigid Coulomb friction in both tangent directions,
//   solved as one friction cone |F_t| <= mu N. A wheel at rest or rolling can hold any lateral force
//   inside the cone with zero lateral slip, forever.
// creep: the rolling-direction friction stays rigid Coulomb (traction unchanged); the lateral force
//   follows the steady-state brush / slip-angle law of a rolling tyre,
//     alpha = atan(v_lat / |v_x|) ~ v_lat / |v_x|,    F_lat = -C_alpha * alpha,
//   i.e. a viscous law F_lat = -c v_lat with c = C_alpha / max(|v_x|, v_min): a rolling tyre holds a
//   lateral force only while it slips sideways (slip angle), so a steady lateral load makes it creep
//   sideways at v_lat = F_lat / c. Both components together stay inside Bullet's friction cone,
//     |F| <= mu N, i.e. |F_lat| <= sqrt((mu N)^2 - F_long^2) when the rolling direction needs F_long.
//   v_x is the wheel centre's speed along the rolling direction (the wheel's travel speed), v_lat the
//   contact's slip speed along the axle's projection on the tangent plane.
//   Below v_min the slip-angle law is frozen at c = C_alpha / v_min: the relaxation-length model
//     (sigma / |v_x|) dF/dt + F = -C_alpha v_lat / |v_x|
//   turns into a lateral spring C_alpha / sigma at standstill, which Bullet's velocity-level contact
//   cannot carry; a finite damper is the stated simplification (docs/physics-findings.md 3.1).
// Units: SI (N, m, s, rad).
namespace inpipe::physics {

enum class WheelLateral { coulomb, creep };

struct WheelLateralModel {
  WheelLateral kind = WheelLateral::coulomb;
  // C_alpha [N/rad] per wheel. Assumed, from the brush model C_alpha = 2 c_py a^2 for a solid rubber
  // tread: shear modulus 1.8 MPa (Shore ~70A), 10 mm wide, 3 mm thick -> c_py = G b / h = 6 MN/m^2;
  // half contact length a ~ 3.4 mm (thin layer, E = 5.5 MPa, 10 N, 52 mm wheel in the 178 mm pipe
  // radius) -> 2 x 6e6 x 3.4e-3^2 = 139 N/rad, about 14 per rad of the ~10 N wheel load.
  double cornering_stiffness_N_per_rad = 140.0;
  // v_min [m/s]. Assumed: sigma / T with relaxation length sigma ~ a = 3.4 mm (brush model) and
  // T = 0.065 s, the stabilizer's half-decay time (docs/physics-findings.md s.5): below it the tyre's
  // lateral force lags the slip over longer than the attitude dynamics and the steady law no longer holds.
  double min_speed_mps = 0.05;
};

// The lateral damping c [N s/m] one wheel presents at travel speed v_x (sign ignored).
double creep_damping_N_s_per_m(const WheelLateralModel& m, double travel_speed_mps);

// The unsaturated creep force [N] along the lateral direction for a lateral slip speed v_lat.
double creep_force_N(const WheelLateralModel& m, double travel_speed_mps, double lateral_slip_mps);

// The lateral force [N] the creep model gives with the friction cone: the creep force, clipped so
// that |(F_long, F_lat)| <= mu_N (the longitudinal force is taken as Coulomb's and kept).
// This is the limit of Bullet's cone rows when the longitudinal row does not saturate; when the
// cone binds, Bullet clips both rows along the direction of their unclipped values instead.
double creep_force_in_cone_N(const WheelLateralModel& m, double travel_speed_mps, double lateral_slip_mps,
                             double mu_normal_N, double longitudinal_N);

// The impulse-level row of a regularized (soft) constraint for one Gauss-Seidel row with effective
// inverse mass A = J M^-1 J^T [1/kg] and pre-solve velocity v0 along it: Bullet solves
//   d(lambda) = rhs - lambda cfm - (J dv) jac_diag_inv,
// and with jac_diag_inv = 1/(A + g), rhs = -v0 jac_diag_inv, cfm = g jac_diag_inv, g = 1/(c dt) its
// fixed point is lambda = -c dt v_new (v_new = v0 + A lambda): the implicit (backward Euler) damper
// F = -c v_new, stable for any c and dt.
struct SoftRow {
  double jac_diag_inv = 0.0, rhs = 0.0, cfm = 0.0;
};
SoftRow damper_row(double inverse_mass_per_kg, double v0_mps, double damping_N_s_per_m, double dt_s);

}  // namespace inpipe::physics
