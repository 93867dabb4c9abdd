// An independent reference solver for the tests, written from the spec with
// plain double and std:: math, sharing no code with firmware/kinematics
// (only the CornerGeometry/Vec3 data structs, as input and output).
//
// Formulation: one unknown, the lower arm's rotation angle theta about its
// pivot axis (Rodrigues). For each theta, in closed form:
//   UBJ  on its arm circle at the design UBJ-LBJ distance
//        (A cos phi + B sin phi = C, branch chosen at design);
//   TRO  by trilateration of three spheres about UBJ, LBJ and the displaced
//        tie-rod inner (side chosen by the design triple product);
//   WC, s from an orthonormal Gram-Schmidt frame of the upright.
// theta is then found by bracketing and bisection on WC_y = WC0_y + travel,
// along the branch of motion that contains the design.
#pragma once

#include "kinematics/corner_geometry.hpp"
#include "kinematics/vec3.hpp"

namespace oracle {

using Point = kingpin::Vec3<double>;

struct Pose {
  double theta_rad;  // lower arm rotation about (lower_front -> lower_rear)
  double phi_rad;    // upper arm rotation about (upper_front -> upper_rear)
  Point ubj;
  Point lbj;
  Point tro;
  Point wheel_centre;
  Point spin_axis;
  Point contact_point;
};

struct Angles {
  double camber_deg;
  double toe_deg;
  double caster_deg;
  double kpi_deg;
  double steer_deg;
  double scrub_mm;
  double trail_mm;
};

struct Solution {
  bool solved;  // false: the target is out of reach of the design's branch
  Pose pose;
  Angles angles;
};

class ExactOracle {
 public:
  explicit ExactOracle(const kingpin::CornerGeometry<double>& g);

  // Pose at wheel travel `travel` (WC rise, mm) and rack travel `rack` (mm).
  Solution solve(double travel, double rack) const;

  // Pose at a given lower-arm angle; false when the links cannot close.
  bool pose_at_angle(double theta_rad, double rack, Pose& out) const;

  // Characteristics of a pose, by the spec's definitions.
  Angles angles_of(const Pose& p) const;

  // A point of the lower (upper) arm body at design, carried to the arm
  // rotation of pose p.
  Point on_lower_arm(const Point& design_point, const Pose& p) const;
  Point on_upper_arm(const Point& design_point, const Pose& p) const;

 private:
  kingpin::CornerGeometry<double> g_;
  double ubj_branch_;   // +1/-1: which root of the UBJ circle equation
  double tro_side_;     // +1/-1: side of the UBJ-LBJ-TRI plane for TRO
  double upright_len_;  // |UBJ - LBJ|
  double tro_to_ubj_;   // sphere radii for the trilateration
  double tro_to_lbj_;
  double tie_rod_len_;
  double wc_in_frame_[3];    // WC - LBJ in the design upright frame
  double spin_in_frame_[3];  // spin axis in the design upright frame
};

}  // namespace oracle
