#include "inpipe/network/straight_pipe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "inpipe/core/error.hpp"

namespace inpipe::network {
namespace {

constexpr double kTol = 1e-12;

StraightPipeSpec spec_14in(double inclination_deg, double length_m = 10.0) {
  StraightPipeSpec spec;
  spec.inner_diameter_m = 14 * 0.0254;  // 0.3556 m, R = 0.1778 m
  spec.length_m = length_m;
  spec.inclination_rad = inclination_deg * M_PI / 180.0;
  return spec;
}

void expect_vec(const Eigen::Vector3d& got, double x, double y, double z, double tol = kTol) {
  EXPECT_NEAR(got.x(), x, tol);
  EXPECT_NEAR(got.y(), y, tol);
  EXPECT_NEAR(got.z(), z, tol);
}

TEST(StraightPipe, Incline30FrameAgainstHandNumbers) {
  const CompiledStraightPipe pipe(spec_14in(30));
  EXPECT_EQ(pipe.length_m(), 10.0);
  EXPECT_NEAR(pipe.radius_at(3.0), 0.1778, 1e-15);
  // cos 30 = 0.8660254037844386, sin 30 = 0.5
  const Eigen::Isometry3d X_WP = pipe.frame_at(2.0);
  expect_vec(X_WP.translation(), 1.7320508075688772, 1.0, 0.0);      // 2 (cos30, sin30, 0)
  expect_vec(X_WP.linear().col(0), 0.8660254037844386, 0.5, 0.0);    // x_P = axis
  expect_vec(X_WP.linear().col(1), -0.5, 0.8660254037844386, 0.0);   // y_P = up, in plane
  expect_vec(X_WP.linear().col(2), 0.0, 0.0, 1.0);                   // z_P = world z
  expect_vec(pipe.axis_W(), 0.8660254037844386, 0.5, 0.0);
  // A point given in P maps to W: (s=2, y_P=0.1, z_P=0.3) -> (1.7320508 - 0.05, 1 + 0.0866025, 0.3)
  expect_vec(X_WP * Eigen::Vector3d(0.0, 0.1, 0.3), 1.6820508075688772, 1.0866025403784439, 0.3);
}

TEST(StraightPipe, FrameWithOriginAndAtTheEnds) {
  StraightPipeSpec spec = spec_14in(30);
  spec.origin_W = Eigen::Vector3d(1.0, 2.0, 3.0);
  const CompiledStraightPipe pipe(spec);
  expect_vec(pipe.frame_at(0.0).translation(), 1.0, 2.0, 3.0);
  expect_vec(pipe.frame_at(2.0).translation(), 2.7320508075688772, 3.0, 3.0);
  expect_vec(pipe.frame_at(10.0).translation(), 1.0 + 8.660254037844386, 7.0, 3.0, 1e-12);
}

TEST(StraightPipe, HorizontalAndVerticalFrames) {
  const CompiledStraightPipe flat(spec_14in(0));
  EXPECT_TRUE(flat.frame_at(1.0).linear().isApprox(Eigen::Matrix3d::Identity(), kTol));
  expect_vec(flat.frame_at(1.0).translation(), 1.0, 0.0, 0.0);

  const CompiledStraightPipe riser(spec_14in(90));
  const Eigen::Isometry3d X_WP = riser.frame_at(4.0);
  expect_vec(X_WP.translation(), 0.0, 4.0, 0.0);        // climbs +y
  expect_vec(X_WP.linear().col(0), 0.0, 1.0, 0.0);
  expect_vec(X_WP.linear().col(1), -1.0, 0.0, 0.0);     // y_P = world -x
  expect_vec(X_WP.linear().col(2), 0.0, 0.0, 1.0);
}

TEST(StraightPipe, NearestSAndPipeFrameOfHandPoints30Deg) {
  const CompiledStraightPipe pipe(spec_14in(30));
  // (0, 2, 0): s = 2 sin30 = 1, y_P = 2 cos30 = 1.7320508, z_P = 0
  EXPECT_NEAR(pipe.nearest_s({0.0, 2.0, 0.0}), 1.0, kTol);
  expect_vec(pipe.to_pipe_frame({0.0, 2.0, 0.0}), 1.0, 1.7320508075688772, 0.0);
  // The point (s=2, y_P=0.1, z_P=0.3) written in W by hand (see the frame test).
  const Eigen::Vector3d p(1.6820508075688772, 1.0866025403784439, 0.3);
  EXPECT_NEAR(pipe.nearest_s(p), 2.0, kTol);
  expect_vec(pipe.to_pipe_frame(p), 2.0, 0.1, 0.3);
  // Behind the start: (-1, 0, 0) has s = -cos30, y_P = sin30; nearest_s clamps to 0.
  EXPECT_EQ(pipe.nearest_s({-1.0, 0.0, 0.0}), 0.0);
  expect_vec(pipe.to_pipe_frame({-1.0, 0.0, 0.0}), -0.8660254037844386, 0.5, 0.0);
  // Past the end: (20, 0, 0) has s = 20 cos30 = 17.32; nearest_s clamps to L = 10.
  EXPECT_EQ(pipe.nearest_s({20.0, 0.0, 0.0}), 10.0);
  expect_vec(pipe.to_pipe_frame({20.0, 0.0, -1.0}), 17.320508075688772, -10.0, -1.0, 1e-12);
}

TEST(StraightPipe, NearestSAndPipeFrameVerticalWithOrigin) {
  StraightPipeSpec spec = spec_14in(90);
  spec.origin_W = Eigen::Vector3d(5.0, -1.0, 0.0);
  const CompiledStraightPipe pipe(spec);
  // (5 - 0.05, -1 + 3, 0.02): s = 3, y_P = +0.05 (y_P is world -x), z_P = 0.02
  const Eigen::Vector3d p(4.95, 2.0, 0.02);
  EXPECT_NEAR(pipe.nearest_s(p), 3.0, kTol);
  expect_vec(pipe.to_pipe_frame(p), 3.0, 0.05, 0.02);
}

TEST(StraightPipe, QueriesOutsideThePipeAreBugs) {
  const CompiledStraightPipe pipe(spec_14in(0));
  EXPECT_THROW(pipe.frame_at(-1e-9), std::logic_error);
  EXPECT_THROW(pipe.frame_at(10.0 + 1e-9), std::logic_error);
  EXPECT_THROW(pipe.radius_at(NAN), std::logic_error);
}

TEST(StraightPipe, UnvalidatedSpecIsABugNotAnInputError) {
  StraightPipeSpec spec = spec_14in(0);
  spec.length_m = -1.0;
  try {
    CompiledStraightPipe pipe(spec);
    FAIL() << "no throw";
  } catch (const InputError&) {
    FAIL() << "threw InputError";
  } catch (const std::logic_error&) {
  }
}

// --- validate ---

struct BadCase {
  const char* name;
  std::function<void(StraightPipeSpec&)> spoil;
  const char* key;
  const char* message_part;  // what the message must say is allowed
};

void expect_input_error(const BadCase& c) {
  StraightPipeSpec spec = spec_14in(30);
  c.spoil(spec);
  try {
    validate(spec, "pipes/main.yaml", "pipe");
    ADD_FAILURE() << c.name << ": no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "pipes/main.yaml") << c.name;
    EXPECT_EQ(e.key_path(), std::string("pipe.") + c.key) << c.name;
    EXPECT_NE(e.detail().find(c.message_part), std::string::npos) << c.name << ": " << e.detail();
  }
}

TEST(StraightPipeValidate, EachBadFieldThrowsInputErrorNamingIt) {
  const BadCase cases[] = {
      {"8.9 in", [](auto& s) { s.inner_diameter_m = 8.9 * 0.0254; }, "inner_diameter_m",
       "[9, 22] in = [0.2286, 0.5588] m"},
      {"22.1 in", [](auto& s) { s.inner_diameter_m = 22.1 * 0.0254; }, "inner_diameter_m",
       "[9, 22] in = [0.2286, 0.5588] m"},
      {"NaN diameter", [](auto& s) { s.inner_diameter_m = NAN; }, "inner_diameter_m", "[9, 22] in"},
      {"length 0", [](auto& s) { s.length_m = 0.0; }, "length_m", "(0, 1000] m"},
      {"length -1", [](auto& s) { s.length_m = -1.0; }, "length_m", "(0, 1000] m"},
      {"length 1000.1", [](auto& s) { s.length_m = 1000.1; }, "length_m", "(0, 1000] m"},
      {"incline -0.1 deg", [](auto& s) { s.inclination_rad = -0.1 * M_PI / 180; }, "inclination_rad",
       "[0, 90] deg"},
      {"incline 91 deg", [](auto& s) { s.inclination_rad = 91 * M_PI / 180; }, "inclination_rad",
       "[0, 90] deg"},
      {"origin inf", [](auto& s) { s.origin_W.y() = INFINITY; }, "origin_W", "finite"},
      {"15 segments", [](auto& s) { s.segments_around = 15; }, "segments_around", "[16, 1024]"},
      {"1025 segments", [](auto& s) { s.segments_around = 1025; }, "segments_around", "[16, 1024]"},
      {"spacing 0", [](auto& s) { s.ring_spacing_m = 0.0; }, "ring_spacing_m", "(0, 0.7112] m"},
      {"spacing > 2 D", [](auto& s) { s.ring_spacing_m = 0.7113; }, "ring_spacing_m", "(0, 0.7112] m"},
  };
  for (const BadCase& c : cases) expect_input_error(c);
}

TEST(StraightPipeValidate, LimitsThemselvesAreAllowed) {
  StraightPipeSpec spec = spec_14in(0);
  for (double d : {0.2286, 0.5588}) {
    for (double incl : {0.0, M_PI / 2}) {
      for (int n : {16, 1024}) {
        spec.inner_diameter_m = d;
        spec.inclination_rad = incl;
        spec.segments_around = n;
        spec.length_m = 1000.0;
        spec.ring_spacing_m = 2 * d;
        EXPECT_NO_THROW(validate(spec, "f", "pipe")) << d << " " << incl << " " << n;
      }
    }
  }
  spec.inclination_rad = 90 * M_PI / 180;  // as a config file's degrees would convert
  EXPECT_NO_THROW(validate(spec, "f", "pipe"));
}

TEST(StraightPipeValidate, EmptyPrefixGivesTheBareFieldName) {
  StraightPipeSpec spec = spec_14in(0);
  spec.length_m = 0.0;
  try {
    validate(spec, "<command line>", "");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path(), "length_m");
  }
}

}  // namespace
}  // namespace inpipe::network
