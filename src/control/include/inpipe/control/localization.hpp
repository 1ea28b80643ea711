#pragma once
// Localization along a known route: wheel odometry that leaves slipping wheels out, fused with the
// IMU, and corrected against the route map where the route's direction changes (bends, a tee
// taken into its branch). An extended Kalman filter over x = (s, k):
//   s  arc length of the robot's reference point (odometry.hpp's axis point), m;
//   k  the odometry's slip fraction: the wheels used turn (1 + k) times farther than they roll
//      (creep under traction, a wrong rolling radius); it is learnt where the map corrects s and
//      kept within +-0.5 (beyond, slip is gross and the slip detector leaves the wheel out).
// No physics, no network module: the route comes through RouteMap below, observations are made up
// by the caller (the simulation's sensors, or a test's analytic motion).
//
// Prediction, every step (dt = t - t_prev):
//   wheels: ds_i = r_w dtheta_i - (w_y z_i - w_z y_i) dt, the rim's travel less the rate term of its
//           contact p_i = (y_i, z_i) in the body's y-z plane measured from the route's centreline,
//           with the gyro's rates (odometry.hpp's r_c (w_y sin mu_i - w_z cos mu_i) when the contacts
//           are not given); ds_w = mean of ds_i over the wheels the slip detector trusts.
//           A contact's speed along body x is that of the centreline point carried by the body plus
//           (w x p_i)_x, so measuring p_i from the centreline makes ds_i the centreline's travel even
//           when the body sits off the pipe's axis. This matters: in the V stance the body sags
//           below the axis and the contacts are not spread evenly around it (the lower ones are
//           farther than 120 deg from the upper one), so in a bend turning up or down the three
//           wheels' mean of r_w dtheta runs ahead or behind the centreline by the contacts'
//           centroid offset over R_b; no mean of the three removes it without p_i;
//   s += ds_w / (1 + k),  P = F P F^T + Q,  F = [[1, -ds_w / (1 + k)^2], [0, 1]],
//        Q = diag(odometry_walk_m2_per_m, slip_fraction_walk_per_m) |v| dt, ds = ds_w / (1 + k), v the
//        low-passed speed (so the readings' jitter at rest adds no variance);
//   no wheel trusted (every wheel slipping, a stall): s += v_b dt with the slip detector's IMU speed
//        v_b, F = I, Q = diag(imu_speed_walk_m2_per_s dt, 0): the IMU carries the robot through.
// Map update (LocalizationParams::map_update, off by default: see "closed loop" below), after every
// map_update_spacing_m of net travel (ds summed, so that standing in a bend
// does not repeat one attitude as new measurements) when the window
// s +- window_sigmas sigma_s overlaps a feature that changes the route's direction:
//   The measured body axis u = R_WB e_x (IMU attitude) against the route's tangent t(s) = R_WP(s)
//   e_x. The robot's attitude deviates from the tangent by a few degrees (what the stabilizer
//   allows, plus transients), modelled as an angle alpha(s) = angle(u, t(s)) with a Gaussian
//   likelihood of standard deviation attitude_deviation_sigma_rad, taken as independent between
//   updates map_update_spacing_m apart. Only the direction of x_B is used: roll is unactuated and
//   free, so R_WB's roll carries no information about s.
//   Because t(s) is constant on straights and turns at 1/R_b in a bend, the likelihood is flat on
//   a straight and peaked in a bend: a prior that reaches a bend's entry before the robot does is
//   cut back to the entry (the robot is still straight), one that lags behind the exit is pushed
//   past it, and inside the bend s is pinned to about sigma_dev R_b. The signature of the rate at
//   entry and exit is in this measurement (the attitude is the rate integrated).
//   The likelihood is evaluated on a grid of grid_points over the window (the map is not linear in s:
//   a linearized update would see nothing while the estimate is on the straight before a bend the
//   robot is already in), the posterior's mean and variance replace s and P_ss, and k follows through
//   its covariance with s (x's joint prior is Gaussian and the attitude depends on s only).
//   An attitude that no s in the window explains within attitude_gate_rad is not used
//   (attitude_unexplained): the robot is upset, not somewhere else.
//
// What it cannot observe (every consumer of s_est should know):
//  - On straights, risers and along a tee's run there is no map information: sigma_s grows with
//    the distance driven (and quadratically through k). Tees taken straight on and reducers have
//    no attitude signature at all; their arm-angle signatures are not used here.
//  - Within a bend s is known only to about sigma_dev R_b: a steady deviation (the stabilizer
//    lagging behind the turn) is a steady bias of that size.
//  - In closed loop, when the controller holds the body's attitude to R_WP at this very estimate,
//    the attitude reports the estimate back, not the route: with a single ring of wheels nothing in
//    the pipe resists a tilt, so the body turns where the estimate turns. The map update then
//    carries no information about the true s: while the estimate is on the straight before a bend
//    its own straight attitude rules the bend out, so the update holds the estimate back at every
//    entry whether it ran ahead or lagged, and a controller lag biases it further. Use the map
//    update only where the body's attitude is set by the pipe (or by a reference independent of
//    s_est); with map_update = false (the default) this is odometry with slip exclusion, the IMU's
//    fallback and an honest uncertainty.
//  - Slip that every wheel shares and the slip detector cannot see (slip_detector.hpp) enters k,
//    which only map updates can learn.
//  - A route whose direction repeats within the window (an S of two equal bends seen with a sigma_s
//    as long as the S) gives a two-humped likelihood; its moments are then a compromise.
//  - The IMU's heading drift (gyro bias integrated) is part of the deviation; an attitude drift
//    beyond attitude_deviation_sigma_rad over a run makes the updates wrong.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace inpipe::control {

// A junction or fitting of the route, for the localizer: where it is, and whether the route's
// direction changes inside it (a bend; a tee taken into its branch, where the direction kinks).
struct RouteFeature {
  enum Kind { bend, reducer, tee_run, tee_branch } kind = bend;
  double s_begin_m = 0.0, s_end_m = 0.0;
  bool changes_direction = true;
  std::string id;
};

// The route as the localizer reads it (the simulation adapts network::Route; tests give analytic
// routes). s in [0, length_m()].
class RouteMap {
 public:
  virtual ~RouteMap() = default;
  virtual double length_m() const = 0;
  // The rotation of the route frame P at s (x_P along the centreline), world W.
  virtual Eigen::Matrix3d R_WP(double s_m) const = 0;
  // In order of s_begin_m.
  virtual const std::vector<RouteFeature>& features() const = 0;
};

struct LocalizationParams {
  // Inferred and assumed, as OdometryParams (r_w from Fig. 6; r_c of a 14 in pipe, used only when
  // the input gives no contacts).
  double wheel_radius_m = 0.052;
  double contact_radius_m = 0.17;
  // Assumed: 1 cm per square-root metre of slip that varies from metre to metre (wheel loads change
  // with the route) on top of k.
  double odometry_walk_m2_per_m = 1.0e-4;
  // Assumed: the slip fraction is known to 3 % at the start (creep of a rubber tyre under traction
  // near its friction limit, and the rolling radius of a sphere wheel touching off its plane, are a
  // few per cent); it wanders by 1 % per square-root metre (traction changes with slope and flow).
  double slip_fraction_sigma0 = 0.03;
  double slip_fraction_walk_per_m = 1.0e-4;
  // Assumed: while no wheel is trusted the IMU's speed is off by about 2 cm/s, correlated over a
  // second: sigma_s grows by (0.02 m/s)^2 x 1 s per second.
  double imu_speed_walk_m2_per_s = 4.0e-4;
  // Assumed: the body axis deviates from the route's tangent by a few degrees: the group's robot
  // settled within +-2 deg (NOTES, related papers), plus transients where a bend begins.
  double attitude_deviation_sigma_rad = 3.0 * M_PI / 180.0;
  // Assumed: deviations 5 cm of travel apart are taken as independent (a fifth of the body length;
  // the stabilizer's transients last a fraction of a second, about a centimetre at crossing speed).
  double map_update_spacing_m = 0.05;
  // Assumed: an attitude more than 10 deg from every tangent in the window is an upset (a third of
  // the monitor's 30 deg unstable angle), not a measurement.
  double attitude_gate_rad = 10.0 * M_PI / 180.0;
  // Numerics of the grid update (assumed): +-4 sigma of the prior in 161 points (20 per sigma). The
  // grid resolves the likelihood while sigma_s / 20 is small against sigma_dev R_b: sigma_s up to
  // about half a metre for a 1.5D bend of a 14 in pipe.
  double window_sigmas = 4.0;
  int grid_points = 161;
  // Assumed: the speed output's low-pass, as SlipParams::wheel_speed_fast_s.
  double speed_time_constant_s = 0.05;
  // Whether the map update runs at all. Off by default: in closed loop with this robot (a single
  // ring of wheels, the stabilizer holding the attitude to the frame at the estimate) the attitude
  // follows the estimate and the update carries no information (see "closed loop" above); it is for
  // a robot, controller or replay whose attitude is set by the pipe.
  bool map_update = false;
};

// Throws std::logic_error (check) on non-positive radii, spacings, sigmas or grid sizes, or negative
// noise densities.
void validate(const LocalizationParams& p);

struct LocalizationState {
  bool initialized = false;
  double t_prev_s = 0.0;
  std::array<double, 3> theta_prev_rad{};
  Eigen::Vector2d x = Eigen::Vector2d::Zero();     // (s_m, k)
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();     // covariance of x
  double v_mps = 0.0;                              // low-passed ds / dt
  double travel_since_update_m = 0.0;  // signed, since the last map update
  int map_updates = 0;         // updates that changed the estimate
  int unexplained = 0;         // attitudes rejected by the gate
  int imu_steps = 0;           // steps carried by the IMU alone
};

// The state at a known start: s = s0_m, k = 0, sigma_s = sigma_s0_m, sigma_k = p.slip_fraction_sigma0.
LocalizationState initial_localization(const LocalizationParams& p, double s0_m, double sigma_s0_m);

struct LocalizationInput {
  double t_s = 0.0;
  std::array<double, 3> encoder_angle_rad{};           // cumulative, + = rolling forward
  Eigen::Vector3d w_B_rad_s = Eigen::Vector3d::Zero();  // gyro
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();   // IMU attitude (body to world)
  // From the slip detector of the same step (slip_detector.hpp): which wheels to use, and the IMU's
  // body speed for when none is.
  std::array<bool, 3> wheel_trusted{true, true, true};
  double body_speed_mps = 0.0;
  // Each wheel's contact in the body's y-z plane, measured from the route's centreline (the arm
  // encoders and arm geometry give it with the body's offset from the pipe's axis); none: r_c at
  // mu_i about the body's axis, right only for a body centred in the pipe.
  std::optional<std::array<Eigen::Vector2d, 3>> contact_yz_m;
};

// One map update that changed the estimate.
struct MapCorrection {
  double t_s = 0.0;
  double s_before_m = 0.0, s_after_m = 0.0;
  double sigma_before_m = 0.0, sigma_after_m = 0.0;
  int feature = -1;  // index into RouteMap::features() of the nearest direction-changing feature
};

struct LocalizationOutput {
  double s_est_m = 0.0;
  double sigma_s_m = 0.0;
  double v_est_mps = 0.0;
  double slip_fraction = 0.0;  // k
  double sigma_slip_fraction = 0.0;
  std::array<bool, 3> wheels_used{};
  bool imu_only = false;             // no wheel trusted this step
  bool attitude_unexplained = false; // a map update was due and the gate rejected the attitude
  std::optional<MapCorrection> correction;
};

struct LocalizationStep {
  LocalizationState state;
  LocalizationOutput output;
};

// One step. The first call only latches the readings. Later calls need t_s > the previous t_s
// (check). s stays within [0, route.length_m()]. Pure.
LocalizationStep localization_step(const LocalizationParams& p, const LocalizationState& state,
                                   const LocalizationInput& in, const RouteMap& route);

// The map update on its own: the posterior of s given the body axis u_W (unit) under a Gaussian
// prior N(s_m, var_m2), on the grid described above. Returns nothing when the likelihood is flat
// over the window (no information) or when the gate rejects u_W (then *unexplained is set).
struct ArcLengthPosterior {
  double mean_m = 0.0;
  double var_m2 = 0.0;
};
std::optional<ArcLengthPosterior> attitude_posterior(const LocalizationParams& p, const RouteMap& route,
                                                     double s_m, double var_m2, const Eigen::Vector3d& u_W,
                                                     bool* unexplained);

}  // namespace inpipe::control
