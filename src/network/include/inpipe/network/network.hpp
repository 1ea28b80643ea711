#pragma once
// A pipe network compiled from its NetworkSpec (network_spec.hpp): the checks on the input, the
// segment tree with the frame at each segment's ends, and routes through it.
//
// What it is for: the simulation places the robot and meshes the wall from CompiledNetwork; the
// controller and the monitor ask a Route "where is the pipe at arc length s", "which arc length is
// nearest to this point" and "what comes next".
//
// Frames and units: as network_spec.hpp (metres, radians, world W with y up; pipe frame P with x_P
// along the centreline, carried rigidly). Every frame is stored once, at the end of the segment
// that produces it, and the next segment starts from that same stored value, so two segments
// that join agree on their common frame bit for bit.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "inpipe/network/network_spec.hpp"

namespace inpipe::network {

// Throws InputError(file, key path, message) for the first bad entry, in the order the entries
// appear in the file (a tee's branch before the segments that follow the tee). Key paths are
// key_prefix + ".segments[2].bend_radius_m", key_prefix + ".segments[4].branch[0].length_m", ...
// Every message says what is allowed and what was given. Last, with every segment valid, the
// pipes must not cross (find_crossing): the error names the later segment's key path, the other
// segment, the two centreline points and the clearance they need.
void validate(const NetworkSpec& spec, const std::string& file, const std::string& key_prefix);

// The wall thickness a pipe of inner radius r is taken to have when two pipes of a network pass
// each other: r / 8, 1/16 of the bore. Assumed: AWWA C900 PVC of DR 18 (wall = outside diameter /
// 18, so 1/16 of the bore), the thickest-walled common water main of 9-22 in; ductile-iron class-52
// walls (0.31-0.44 in) are thinner. The wall is not meshed (the mesh is the bore's surface).
double assumed_wall_thickness_m(double inner_radius_m);

// Two parts of a network whose pipes would fill the same space: somewhere their centrelines come
// within distance_m of each other, where the bores and the walls need needed_m = r_a + w_a + r_b +
// w_b (w: assumed_wall_thickness_m).
struct Crossing {
  // The later part in the file (a), the earlier (b): a segment's path without the key prefix
  // ("segments[5]", "segments[2].branch[0]"), its id, and whether the part is the tee's branch leg
  // (from the tee's centre to its branch's end ring) rather than its run.
  std::string path_a, id_a, path_b, id_b;
  bool branch_leg_a = false, branch_leg_b = false;
  Eigen::Vector3d point_a_W = Eigen::Vector3d::Zero(), point_b_W = Eigen::Vector3d::Zero();
  double radius_a_m = 0.0, radius_b_m = 0.0;  // inner radii there
  double distance_m = 0.0, needed_m = 0.0;
};

// The pipes' crossing that comes first in the file (by the later part, then the earlier, then the
// distance), or none. Each segment of spec must be valid (validate() calls this after its other
// checks). Where the centreline comes back near itself, the distance between its two stretches has
// a local minimum over both; those minima are found on samples of the centreline (spacing about a
// quarter of the smallest inner radius) and refined on the legs themselves. Parts that touch by
// construction never cross: the centreline near itself (it has no such minimum within half a turn
// of its tightest bend), and a tee's run with its own branch leg (the tee's opening).
std::optional<Crossing> find_crossing(const NetworkSpec& spec);

// The shortest branch_length_m (from the run's axis to the branch's end ring) for which the
// branch's end ring lies entirely outside the run's wall: (R + r cos(angle)) / sin(angle), m.
// R, r: run and branch inner radii; angle: branch angle in [45, 90] deg.
double tee_branch_ring_clear_length_m(double run_radius_m, double branch_radius_m, double branch_angle_rad);

// How far along the run's axis the opening reaches from the tee's centre (toward the side the
// branch leans to): (R cos(angle) + r) / sin(angle), m. The other side reaches (R cos(angle) - r) /
// sin(angle), which is never farther from the centre.
double tee_opening_half_length_m(double run_radius_m, double branch_radius_m, double branch_angle_rad);

// Where a straight line of a tee's run wall (the generator at angle phi about the run's axis from
// the branch's direction) runs through the branch's opening: [begin, end] along the run's axis from
// the tee's centre (where the axes meet; positive toward the side the branch leans to), m. None when
// the line misses the opening: R |sin phi| >= r, or the far half of the wall (cos phi <= 0).
// The generator's point u x + R e(phi) is on the branch cylinder (axis cos(a) x + sin(a) d through
// the centre, radius r) where sin^2(a) u^2 - 2 R cos(phi) sin(a) cos(a) u + R^2 (1 - cos^2(phi)
// sin^2(a)) - r^2 = 0, i.e. u = (R cos(phi) cos(a) -/+ sqrt(r^2 - R^2 sin^2(phi))) / sin(a); both
// roots lie on the branch's side of the run's axis when cos(phi) > 0 (r <= R).
struct AxialInterval {
  double begin_m = 0.0, end_m = 0.0;
};
std::optional<AxialInterval> tee_opening_on_run_line(double run_radius_m, double branch_radius_m,
                                                     double branch_angle_rad, double phi_rad);

// One smooth piece of centreline: a straight line (straight, reducer, tee run, tee branch leg) or a
// circular arc (bend). t is the arc length from the leg's start, in [0, length_m].
struct CentrelineLeg {
  bool is_arc = false;
  Eigen::Isometry3d X_W_begin = Eigen::Isometry3d::Identity();  // frame at t = 0
  Eigen::Isometry3d X_W_end = Eigen::Isometry3d::Identity();    // frame at t = length_m, stored once
  double length_m = 0.0;
  double radius_begin_m = 0.0;  // inner radius at t = 0 (linear in t up to radius_end_m)
  double radius_end_m = 0.0;
  // Arcs only: centreline radius, angle turned, and the unit direction toward the bend's centre in
  // P coordinates, (0, cos(turn), sin(turn)); it is the same at every t because the frame turns
  // about x_P cross that direction.
  double bend_radius_m = 0.0;
  double angle_rad = 0.0;
  Eigen::Vector3d toward_centre_P = Eigen::Vector3d::Zero();

  // Frame P at t; returns X_W_begin at t <= 0 and X_W_end at t >= length_m exactly.
  Eigen::Isometry3d frame_at(double t) const;
  double radius_at(double t) const;
  // The t in [t_lo, t_hi] whose centreline point is nearest to p_W (the smallest such t on ties).
  double nearest_t(const Eigen::Vector3d& p_W, double t_lo, double t_hi) const;
};

// One segment of the compiled tree.
struct CompiledSegment {
  SegmentKind kind = SegmentKind::straight;
  std::string id;         // as given, or "<kind><index>" in the main chain and
                          // "<tee id>/<kind><index>" in a tee's branch chain
  std::string spec_path;  // where it came from, without the key prefix: "segments[4].branch[0]"
  int chain = 0;          // index into CompiledNetwork::chains()
  int index_in_chain = 0;
  // The centreline of the segment (for a tee: its run). leg.X_W_begin is bitwise the previous
  // segment's leg.X_W_end (or the chain's start frame), likewise the radius.
  CentrelineLeg leg;
  // Tees only.
  double branch_angle_rad = 0.0;
  double branch_toward_rad = 0.0;
  // From the tee's centre, in the branch frame (run frame rotated by the branch angle), to the
  // branch's end ring; branch_leg.X_W_end is the start frame of the branch chain.
  CentrelineLeg branch_leg;
  int branch_chain = -1;  // index into chains()
};

// A chain of segments: the main chain (index 0) from the network's start, or a tee's branch.
struct Chain {
  int parent_tee = -1;        // segment index of the tee it branches from; -1: main chain
  std::vector<int> segments;  // indices into CompiledNetwork::segments(), in order; may be empty
  Eigen::Isometry3d X_W_begin = Eigen::Isometry3d::Identity();  // bitwise the tee's branch_leg.X_W_end
  double radius_begin_m = 0.0;
  // The frame and radius at its end (the last segment's, or the start's for an empty chain).
  const Eigen::Isometry3d& X_W_end(const std::vector<CompiledSegment>& all) const;
  double radius_end_m(const std::vector<CompiledSegment>& all) const;
};

// The point of the whole network's centreline (every chain, including tee branch legs) nearest to
// a point.
struct CentrelinePoint {
  int segment = -1;
  bool on_branch_leg = false;  // tees: on the branch leg rather than the run
  double t_m = 0.0;            // along that leg
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();
  double distance_m = 0.0;
};

class Route;

// The immutable geometry of a network.
class CompiledNetwork {
 public:
  // spec must have passed validate(); an invalid spec is our bug (std::logic_error).
  explicit CompiledNetwork(const NetworkSpec& spec);

  const std::string& name() const { return name_; }
  const std::vector<CompiledSegment>& segments() const { return segments_; }
  const std::vector<Chain>& chains() const { return chains_; }
  // Index of the segment with this id, or -1.
  int find(const std::string& id) const;
  double min_inner_diameter_m() const { return min_inner_diameter_m_; }
  double max_inner_diameter_m() const { return max_inner_diameter_m_; }
  CentrelinePoint nearest_on_centreline(const Eigen::Vector3d& p_W) const;

  // The route that the choices select; spec must have passed validate(network, spec, ...), or
  // std::logic_error.
  Route route(const RouteSpec& spec) const;

 private:
  std::string name_;
  std::vector<CompiledSegment> segments_;
  std::vector<Chain> chains_;
  double min_inner_diameter_m_ = 0.0, max_inner_diameter_m_ = 0.0;
};

// Every tee the route meets needs a choice, and every choice must name a tee the route meets.
// Key paths, as a scenario's `route: {TEE_ID: run|branch}` map spells them: key_prefix (a missing
// choice: the map needs an entry), key_prefix + ".<id>" (a choice that names no tee on the route).
void validate(const CompiledNetwork& network, const RouteSpec& spec, const std::string& file,
              const std::string& key_prefix);

// Which part of a segment a route piece is.
enum class RoutePart {
  whole,          // the whole segment (a tee taken straight on: its whole run)
  run_to_centre,  // a tee taken into the branch: its run up to the centre
  branch_leg,     // ... then its branch leg from the centre to the branch's end ring
};

// One piece of a route: s in [s_begin_m, s_end_m].
struct RoutePiece {
  int segment = -1;
  SegmentKind kind = SegmentKind::straight;
  std::string id;
  RoutePart part = RoutePart::whole;
  double s_begin_m = 0.0, s_end_m = 0.0;
  CentrelineLeg leg;  // t = s - s_begin_m
};

// A bend, reducer or tee ahead of (or around) the robot.
struct Junction {
  SegmentKind kind = SegmentKind::bend;
  std::string id;
  int segment = -1;
  double s_begin_m = 0.0;  // where the route enters the segment
  double s_end_m = 0.0;    // where it leaves it (a tee taken into the branch: the branch's end ring)
  double angle_rad = 0.0;  // bend: angle turned; tee: its branch angle (whichever way is taken); reducer: 0
  // Unit, in the y-z plane of the frame at s_begin_m (P coordinates): where the route turns
  // (the bend's turn direction, or the branch direction when the branch is taken). Zero for
  // reducers and for tees taken straight on.
  Eigen::Vector3d turn_toward_P = Eigen::Vector3d::Zero();
  // Tees only: where the branch opening is, in the same coordinates, whichever way is taken.
  Eigen::Vector3d opening_toward_P = Eigen::Vector3d::Zero();
  std::optional<TeeChoice> choice;  // tees only
  double radius_begin_m = 0.0;      // inner radius where the route enters
  double radius_end_m = 0.0;        // ... and where it leaves (a tee's branch radius when taken)
  double bend_radius_m = 0.0;       // bends only: centreline radius
  double branch_radius_m = 0.0;     // tees only
};

// Curvature of the route's centreline at s.
struct Curvature {
  double curvature_per_m = 0.0;                               // 1 / bend radius in bends, else 0
  Eigen::Vector3d toward_centre_P = Eigen::Vector3d::Zero();  // unit (P at s) in bends, else zero
};

// The path from the network's start to the end of the chain the choices lead to, parametrized by
// arc length s along the centreline, s in [0, length_m()].
//
// At a join s belongs to the piece that starts there (the last piece at s = length_m()). Every
// query is continuous in s except where the route takes a tee's branch: at the tee's centre the
// frame jumps from the run frame to the branch frame (a kink of the branch angle) and the radius
// from the run's to the branch's; at that s the answer is the branch's.
//
// Queries other than next_junction throw std::logic_error for s outside [0, length_m()].
class Route {
 public:
  double length_m() const { return length_m_; }
  const std::vector<RoutePiece>& pieces() const { return pieces_; }
  const std::vector<Junction>& junctions() const { return junctions_; }

  // Inner radius at s (linear in s along reducers).
  double radius_at(double s) const;
  // Pipe frame P at s: origin on the centreline, x_P along it.
  Eigen::Isometry3d frame_at(double s) const;
  // The piece that contains s (see the join rule above).
  const RoutePiece& segment_at(double s) const;
  Curvature curvature_at(double s) const;

  // Arc length of the route's centreline point nearest to p_W, over the whole route (the smallest
  // s on ties). Cost grows with the number of pieces.
  double nearest_s(const Eigen::Vector3d& p_W) const;
  // The same, restricted to s in [s_hint - window_m, s_hint + window_m] (clipped to the route):
  // only the pieces overlapping that window are searched, so the cost does not grow with the
  // route's length. window_m >= 0.
  double nearest_s(const Eigen::Vector3d& p_W, double s_hint, double window_m) const;

  // The first junction that ends after s (s_end_m > s): the one the robot is in, or else the next
  // one ahead. None past the last junction. Any s is accepted.
  std::optional<Junction> next_junction(double s) const;

 private:
  friend class CompiledNetwork;
  Route(std::vector<RoutePiece> pieces, std::vector<Junction> junctions);
  // Index of the piece containing s.
  size_t piece_index(double s) const;

  std::vector<RoutePiece> pieces_;
  std::vector<Junction> junctions_;
  double length_m_ = 0.0;
};

// The inclination of frame X_WP's axis x_P above the horizontal, rad in [-pi/2, pi/2].
double inclination_of(const Eigen::Isometry3d& X_WP);

}  // namespace inpipe::network
