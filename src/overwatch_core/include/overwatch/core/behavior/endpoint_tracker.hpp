#pragma once
// Where the endpoint beacon is, in the odometry frame: a 2-D Kalman filter over beacon sightings.
// A sighting is precise in bearing and coarse in range, so its covariance is elongated along the
// line of sight; odometry drift is modelled as growth of the covariance with distance driven.
// Between sightings (beacon occluded by cover) the estimate carries the robot on dead reckoning.
#include <Eigen/Core>
#include <optional>

namespace overwatch::behavior {

struct EndpointTrackerOptions {
  double range_sigma_fraction = 0.07;  // range error per metre of range (apparent-size estimate)
  double range_sigma_floor_m = 0.05;
  double bearing_sigma_rad = 0.012;      // about two pixels at 320 px over 60 degrees
  double clipped_range_sigma_m = 3.0;    // range known only as an upper bound
  double drift_sigma_per_sqrt_m = 0.05;  // odometry: position variance grows by sigma^2 per metre
  double gate_sigma = 5.0;               // sightings this many sigma off are outliers...
  int max_rejections = 4;                // ...until this many in a row AGREE with each other: then
                                         // the estimate is the one that is off, and is replaced
};

class EndpointTracker {
 public:
  explicit EndpointTracker(const EndpointTrackerOptions& options = {});

  // A sighting from a camera at `from` (odometry frame), along odometry-frame bearing_rad.
  // Returns false when it was rejected as an outlier.
  bool Observe(const Eigen::Vector2d& from, double bearing_rad, double range_m,
               bool range_is_upper_bound);
  // A prior from elsewhere (a teammate's estimate), taken only while the tracker has no sighting
  // of its own (replacing an earlier prior): mean, with an isotropic one-sigma error of sigma_m.
  // sightings() stays 0; the next sightings refine it (or, when far off, replace it as any
  // estimate is replaced). Returns whether it was taken.
  bool Seed(const Eigen::Vector2d& mean, double sigma_m);
  // The robot drove distance_m since the last call (odometry).
  void Predict(double distance_m);

  std::optional<Eigen::Vector2d> position() const;
  // One-sigma extent of the estimate, metres (sqrt of the covariance's largest eigenvalue).
  double sigma_m() const;
  int sightings() const { return sightings_; }

 private:
  Eigen::Matrix2d SightingCovariance(double bearing_rad, double range_m, bool clipped) const;
  bool Reject(const Eigen::Vector2d& z, const Eigen::Matrix2d& r);

  EndpointTrackerOptions options_;
  bool initialized_ = false;
  Eigen::Vector2d mean_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov_ = Eigen::Matrix2d::Identity();
  int rejections_ = 0;  // consecutive outliers consistent with candidate_
  Eigen::Vector2d candidate_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d candidate_cov_ = Eigen::Matrix2d::Identity();
  int sightings_ = 0;
};

}  // namespace overwatch::behavior
