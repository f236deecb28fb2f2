#pragma once
// Bearing math under GetWayPointBearing, KeepEyesOnWaypoint and OrientVehicle (3.1.5, 3.1.7,
// 3.3.1).
//
// Frames (REP-103): angles in radians, counter-clockwise positive. Heading is the robot's yaw in
// the world frame (x right/east, y up/north, 0 = +x). Pan is the camera's yaw relative to the
// robot body, positive = to the left. Image x grows to the right, so a target right of centre
// has a negative angle.
//
// Pixel convention: pixel i is centred on x = i, so the optical axis is at x = (width - 1) / 2;
// the focal length is f = (width / 2) / tan(hfov / 2) (the image edges at x = -0.5 and
// width - 0.5 are at +-hfov/2). Non-finite inputs give NaN.
namespace overwatch::vision {

struct CameraModel {
  int width_px = 320;        // >= 1
  double hfov_rad = 1.0472;  // (0, pi); 60 degrees
  // Throws std::invalid_argument naming the field when out of range.
  void Validate() const;
};

// Wraps to (-pi, pi].
double WrapAngle(double rad);
// Camera-relative angle of image column x (pinhole model), in (-pi/2, pi/2).
// Precondition (asserted): camera.Validate() passes.
double PixelToAngle(double x_px, const CameraModel& camera);
// Inverse of PixelToAngle; may fall outside [0, width) when the angle is outside the view.
// Angles at or beyond +-pi/2 (behind the image plane) give -inf / +inf.
double AngleToPixel(double angle_rad, const CameraModel& camera);
// Vehicle-centric bearing: pan + camera-relative angle, wrapped.
double LocalBearing(double pan_rad, double camera_angle_rad);
// Absolute (world) bearing: heading + local bearing, wrapped.
double AbsoluteBearing(double heading_rad, double local_bearing_rad);
// Signed smallest difference a - b, wrapped to (-pi, pi].
double AngleDifference(double a_rad, double b_rad);

double DegToRad(double deg);
double RadToDeg(double rad);

}  // namespace overwatch::vision
