#pragma once
// The pipe wall as the network describes it (no facets): plain data built in sim from the compiled
// network (sim/analytic_wall.hpp), and the contact of a sphere (a wheel) with it. No Bullet here;
// physics/analytic_wall_collision.* registers it with Bullet's dispatcher for sphere colliders.
//
// Pieces, each with its frame P at its start (x_P along the centreline, origin on it; world
// coordinates, metres):
//  - cylinder: a straight of length_m and radius_begin_m;
//  - cone: a concentric reducer, the radius linear from radius_begin_m to radius_end_m over length_m;
//  - torus: a bend of centreline radius bend_radius_m turning angle_rad toward toward_centre_P (unit,
//    in P's y-z plane); the frame turns about x_P x toward_centre_P, as network.hpp's CentrelineLeg;
//  - tee: the run, a cylinder of length_m and radius_begin_m, with the branch opening cut where it
//    meets the branch's bore, and the branch's wall from that intersection curve to its end ring:
//    a cylinder of branch_radius_m along x of X_W_branch (the branch frame at the tee's centre, on
//    the run's axis), branch_length_m from the run's axis to the end ring.
// The wall of a piece is where its surface lies outside every other bore of the piece (a tee's run
// wall has a hole where the branch is, and its branch wall starts on the run's wall); pieces meet
// at rings (as network.hpp joins segments).
//
// Contact of a sphere (centre c, radius rho) with a piece: the point q of the piece's wall nearest
// to c, with the normal into the bore and the separation |c - q| - rho (negative: penetration).
//  - On a surface (cylinder, cone, torus; a tee's run or branch wall): the foot point of c on the
//    surface, valid where c lies inside that surface's bore, the foot is on the piece's own stretch
//    (its arc-length range) and, in a tee, outside the other bore.
//  - On an edge that points into the bore: a tee's opening (the intersection curve of its two bores,
//    a closed curve parametrized by the branch generator's angle; its nearest points are found by
//    sampling 64 angles and refining each local minimum by golden-section search to 1e-9 rad), and
//    the start ring of a piece whose wall turns toward the axis there (ridge_at_begin: the wall's
//    slope dr/dt at the piece's start is larger than the previous piece's at its end -- the end of
//    a narrowing cone, the start of a widening one). Smooth joins (bends, straights, equal slopes)
//    have no edge: the foot point on one side or the other is the contact.
//    An opening's edge point counts only where no surface foot of the tee is nearer (near a valid
//    foot the edge is never the nearest wall point).
// Each piece gives at most one surface contact and at most two opening-edge contacts; contacts
// with a separation above max_separation_m are left out. Exact for the geometry above to rounding
// (the opening's curve to the refinement's 1e-9 rad).
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace inpipe::physics {

struct WallPiece {
  enum class Kind { cylinder, cone, torus, tee };
  Kind kind = Kind::cylinder;
  Eigen::Isometry3d X_W_begin = Eigen::Isometry3d::Identity();
  double length_m = 0.0;             // along the centreline (a bend: bend_radius_m x angle_rad)
  double radius_begin_m = 0.0;
  double radius_end_m = 0.0;         // cone; equal to radius_begin_m for the others
  double bend_radius_m = 0.0;        // torus
  double angle_rad = 0.0;            // torus
  Eigen::Vector3d toward_centre_P = Eigen::Vector3d::Zero();  // torus
  Eigen::Isometry3d X_W_branch = Eigen::Isometry3d::Identity();  // tee
  double branch_radius_m = 0.0;      // tee
  double branch_length_m = 0.0;      // tee: from the run's axis to the branch's end ring
  bool ridge_at_begin = false;       // the start ring is an edge pointing into the bore (see above)
};

struct AnalyticWallSpec {
  std::vector<WallPiece> pieces;
};

struct WallContact {
  int piece = -1;
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();   // on the wall
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();  // unit, from the wall into the bore
  double separation_m = 0.0;                            // |c - q| - rho, negative when penetrating
};

// The compiled form: the pieces with what every query needs precomputed (bounding spheres, a
// tee's opening curve sampled). Immutable; shared by every world built from one Wall.
class AnalyticWall {
 public:
  // Throws std::invalid_argument for a piece with a non-positive length or radius, a torus whose
  // toward_centre_P is not a unit vector in P's y-z plane, a tee whose branch is wider than its run.
  explicit AnalyticWall(AnalyticWallSpec spec);
  ~AnalyticWall();
  AnalyticWall(const AnalyticWall&) = delete;
  AnalyticWall& operator=(const AnalyticWall&) = delete;
  const std::vector<WallPiece>& pieces() const { return spec_.pieces; }
  // Every contact of the sphere (c_W, rho) with the wall whose separation is at most
  // max_separation_m, appended to `out` (which is cleared first), piece by piece in order.
  void sphere_contacts(const Eigen::Vector3d& c_W, double radius_m, double max_separation_m,
                       std::vector<WallContact>& out) const;
  // The axis-aligned box holding every piece's wall (world).
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }

  struct Compiled;  // per piece, internal

 private:
  static void tee_contacts(int id, const WallPiece& p, const Compiled& k, const Eigen::Vector3d& c, double rho,
                           double max_sep, std::vector<WallContact>& out);
  AnalyticWallSpec spec_;
  std::vector<Compiled> compiled_;
  Eigen::AlignedBox3d bounds_;
};

}  // namespace inpipe::physics
