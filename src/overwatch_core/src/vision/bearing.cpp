#include "overwatch/core/vision/bearing.hpp"

#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace overwatch::vision {
namespace {

constexpr double kPi = 3.14159265358979323846;

double FocalPx(const CameraModel& camera) {
  assert(camera.width_px >= 1 && camera.hfov_rad > 0 && camera.hfov_rad < kPi);
  return 0.5 * camera.width_px / std::tan(0.5 * camera.hfov_rad);
}

double OpticalAxisPx(const CameraModel& camera) { return 0.5 * (camera.width_px - 1); }

}  // namespace

void CameraModel::Validate() const {
  if (width_px < 1) {
    throw std::invalid_argument("CameraModel.width_px = " + std::to_string(width_px) +
                                ": must be >= 1");
  }
  if (!(hfov_rad > 0 && hfov_rad < kPi)) {
    throw std::invalid_argument("CameraModel.hfov_rad = " + std::to_string(hfov_rad) +
                                ": must be in (0, pi)");
  }
}

double WrapAngle(double rad) {
  double wrapped = std::remainder(rad, 2 * kPi);  // [-pi, pi]; NaN for non-finite input
  if (wrapped <= -kPi) wrapped += 2 * kPi;
  return wrapped;
}

double PixelToAngle(double x_px, const CameraModel& camera) {
  return std::atan((OpticalAxisPx(camera) - x_px) / FocalPx(camera));
}

double AngleToPixel(double angle_rad, const CameraModel& camera) {
  if (std::isnan(angle_rad)) return angle_rad;
  if (angle_rad >= kPi / 2) return -std::numeric_limits<double>::infinity();
  if (angle_rad <= -kPi / 2) return std::numeric_limits<double>::infinity();
  return OpticalAxisPx(camera) - FocalPx(camera) * std::tan(angle_rad);
}

double LocalBearing(double pan_rad, double camera_angle_rad) {
  return WrapAngle(pan_rad + camera_angle_rad);
}

double AbsoluteBearing(double heading_rad, double local_bearing_rad) {
  return WrapAngle(heading_rad + local_bearing_rad);
}

double AngleDifference(double a_rad, double b_rad) { return WrapAngle(a_rad - b_rad); }

double DegToRad(double deg) { return deg * (kPi / 180.0); }
double RadToDeg(double rad) { return rad * (180.0 / kPi); }

}  // namespace overwatch::vision
