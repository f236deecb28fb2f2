#include "camera_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "geometry2d.hpp"

namespace overwatch::sim {
namespace {

// Base colours (RGB, 0-255 before lighting). Neutral tones have low saturation by design.
const cv::Vec3f kWallGrey(150, 150, 150);
const cv::Vec3f kCoverYellow(235, 205, 40);
const cv::Vec3f kRobotDark(60, 60, 64);
const cv::Vec3f kFloor(118, 110, 100);
const cv::Vec3f kCeiling(205, 205, 210);
const cv::Vec3f kPanelRed(215, 35, 35);
const cv::Vec3f kPanelBlue(35, 55, 210);
constexpr double kFarM = 1e4;

cv::Vec3f WallColor(Material m) { return m == Material::kCover ? kCoverYellow : kWallGrey; }

double Incidence(const Eigen::Vector2d& dir, const Eigen::Vector2d& normal) {
  return 0.75 + 0.25 * std::abs(dir.dot(normal));
}

// Fills `count` pixels from p with one colour by doubling copies.
void FillPixels(std::uint8_t* p, int count, const cv::Vec3b& c) {
  if (count <= 0) return;
  p[0] = c[0];
  p[1] = c[1];
  p[2] = c[2];
  std::size_t done = 3;
  const std::size_t total = static_cast<std::size_t>(count) * 3;
  while (done < total) {
    const std::size_t n = std::min(done, total - done);
    std::memcpy(p + done, p, n);
    done += n;
  }
}

// Rows y0..y1 of column x; the colour is held in locals so the stores cannot alias it.
void FillColumn(cv::Mat& rgb, int x, int y0, int y1, const cv::Vec3b& c) {
  if (y1 < y0) return;
  const std::size_t step = rgb.step[0];
  std::uint8_t* p = rgb.ptr<std::uint8_t>(y0) + 3 * static_cast<std::size_t>(x);
  const std::uint8_t r = c[0];
  const std::uint8_t g = c[1];
  const std::uint8_t b = c[2];
  for (int y = y0; y <= y1; ++y, p += step) {
    p[0] = r;
    p[1] = g;
    p[2] = b;
  }
}

}  // namespace

CameraRenderer::CameraRenderer(const Arena& arena, const CameraOptions& options,
                               std::uint64_t noise_seed)
    : options_(options),
      wall_height_m_(arena.wall_height_m),
      endpoint_(arena.endpoint),
      focal_px_(0.5 * options.width_px / std::tan(0.5 * options.hfov_rad)),
      cx_(0.5 * options.width_px),
      cy_(0.5 * options.height_px) {
  for (int x = 0; x < options_.width_px; ++x) {
    col_cos_.push_back(std::cos(ColumnAngle(x)));
    col_sin_.push_back(std::sin(ColumnAngle(x)));
  }
  for (int y = 0; y < options_.height_px; ++y) {
    const double below = (y + 0.5) - cy_;
    floor_depth_m_.push_back(
        below > 0 ? static_cast<float>(focal_px_ * options_.mount_height_m / below) : 0.0f);
  }
  noise_offset_ = static_cast<int>(std::ceil(3.0 * options_.noise_sigma));
  if (noise_offset_ > 0) {
    cv::Mat noise(options_.height_px + kNoiseMargin, options_.width_px + kNoiseMargin, CV_32FC3);
    cv::RNG rng(noise_seed);
    rng.fill(noise, cv::RNG::NORMAL, noise_offset_, options_.noise_sigma);
    noise.convertTo(noise_bank_, CV_8UC3);  // rounds and saturates
  }
}

double CameraRenderer::ColumnAngle(int x) const { return std::atan2(cx_ - (x + 0.5), focal_px_); }

double CameraRenderer::DistanceShade(double depth_m) const {
  return std::max(options_.distance_shading_floor,
                  1.0 / (1.0 + options_.distance_shading_per_m * depth_m));
}

cv::Vec3b CameraRenderer::Shade(const cv::Vec3f& rgb, double factor) const {
  const auto channel = [&](float v) {
    return cv::saturate_cast<std::uint8_t>(v * factor - noise_offset_);
  };
  return {channel(rgb[0]), channel(rgb[1]), channel(rgb[2])};
}

void CameraRenderer::Rows(double z0_m, double z1_m, double depth_m, int* y0, int* y1) const {
  const double limit = 4.0 * options_.height_px;  // keeps the casts below in range
  const double v_top = std::clamp(cy_ - focal_px_ * (z1_m - options_.mount_height_m) / depth_m,
                                  -limit, limit);
  const double v_bottom = std::clamp(cy_ - focal_px_ * (z0_m - options_.mount_height_m) / depth_m,
                                     -limit, limit);
  *y0 = std::max(0, static_cast<int>(std::ceil(v_top - 0.5)));
  *y1 = std::min(options_.height_px - 1, static_cast<int>(std::ceil(v_bottom - 0.5)) - 1);
}

void CameraRenderer::FillBackground(double gain, cv::Mat& rgb) const {
  const cv::Vec3b ceiling = Shade(kCeiling, gain);
  for (int y = 0; y < options_.height_px; ++y) {
    const double depth = floor_depth_m_[static_cast<std::size_t>(y)];
    const cv::Vec3b c =
        depth > 0 ? Shade(kFloor, gain * DistanceShade(depth)) : ceiling;
    FillPixels(rgb.ptr<std::uint8_t>(y), options_.width_px, c);
  }
}

void CameraRenderer::Render(const Scene& scene, const CameraView& view, cv::Mat& rgb) const {
  rgb.create(options_.height_px, options_.width_px, CV_8UC3);
  FillBackground(view.gain, rgb);
  const Eigen::Vector2d axis(std::cos(view.yaw_rad), std::sin(view.yaw_rad));
  for (int x = 0; x < options_.width_px; ++x) RenderColumn(scene, view, axis, x, rgb);
  if (!noise_bank_.empty()) {
    const cv::Rect window(std::clamp(view.noise_dx, 0, kNoiseMargin - 1),
                          std::clamp(view.noise_dy, 0, kNoiseMargin - 1), options_.width_px,
                          options_.height_px);
    cv::add(rgb, noise_bank_(window), rgb);
  }
}

void CameraRenderer::RenderColumn(const Scene& scene, const CameraView& view,
                                  const Eigen::Vector2d& axis, int x, cv::Mat& rgb) const {
  const double c = col_cos_[static_cast<std::size_t>(x)];
  const double s = col_sin_[static_cast<std::size_t>(x)];
  const Eigen::Vector2d dir(axis.x() * c - axis.y() * s, axis.y() * c + axis.x() * s);
  const auto hit = scene.CastWalls(view.position, dir, kFarM);
  const double wall_t = hit ? hit->t_m : kFarM;
  if (hit) {
    const WallSegment& w = scene.walls()[static_cast<std::size_t>(hit->index)];
    const double depth = wall_t * c;
    const double light =
        view.gain * Incidence(dir, w.normal) * DistanceShade(depth);
    int y0 = 0;
    int y1 = -1;
    Rows(0.0, wall_height_m_, depth, &y0, &y1);
    FillColumn(rgb, x, y0, y1, Shade(WallColor(w.material), light));
  }
  const WallSegment& panel = scene.panel();
  double u = 0;
  const auto panel_t = geo::RaySegment(view.position, dir, panel.a, panel.b, &u);
  if (panel_t && *panel_t <= wall_t + 0.01 && dir.dot(panel.normal) < 0) {
    const double depth = *panel_t * c;
    const double light =
        view.gain * Incidence(dir, panel.normal) * DistanceShade(depth);
    DrawPanel(x, u, depth, light, rgb);
  }
  DrawCylinders(scene, view, dir, x, wall_t, rgb);
}

// Square (i, j) counts from the viewer's top-left; even i + j is red.
void CameraRenderer::DrawPanel(int x, double u, double depth_m, double light,
                               cv::Mat& rgb) const {
  const double half = 0.5 * endpoint_.width_m;
  const double top = endpoint_.center_height_m + half;
  int y0 = 0;
  int y1 = -1;
  Rows(endpoint_.center_height_m - half, top, depth_m, &y0, &y1);
  const int n = endpoint_.squares;
  const int i = std::min(n - 1, static_cast<int>(u * n));
  const cv::Vec3b red = Shade(kPanelRed, light);
  const cv::Vec3b blue = Shade(kPanelBlue, light);
  for (int y = y0; y <= y1; ++y) {
    const double z = options_.mount_height_m + (cy_ - (y + 0.5)) * depth_m / focal_px_;
    const int j = std::clamp(static_cast<int>((top - z) / endpoint_.width_m * n), 0, n - 1);
    rgb.ptr<cv::Vec3b>(y)[x] = ((i + j) % 2 == 0) ? red : blue;
  }
}

// Cylinders nearer than the wall, painted far to near.
void CameraRenderer::DrawCylinders(const Scene& scene, const CameraView& view,
                                   const Eigen::Vector2d& dir, int x, double wall_t,
                                   cv::Mat& rgb) const {
  std::array<std::pair<double, int>, 16> hits{};
  std::size_t count = 0;
  const auto& cylinders = scene.cylinders();
  for (std::size_t k = 0; k < cylinders.size() && count < hits.size(); ++k) {
    if (cylinders[k].robot >= 0 && cylinders[k].robot == view.robot) continue;
    const auto t = geo::RayCircle(view.position, dir, cylinders[k].center, cylinders[k].radius_m);
    if (t && *t < wall_t) hits[count++] = {*t, static_cast<int>(k)};
  }
  std::sort(hits.begin(), hits.begin() + count, [](const auto& a, const auto& b) { return a.first > b.first; });
  const double c = col_cos_[static_cast<std::size_t>(x)];
  for (std::size_t k = 0; k < count; ++k) {
    const Cylinder& cyl = cylinders[static_cast<std::size_t>(hits[k].second)];
    const Eigen::Vector2d normal = (view.position + hits[k].first * dir - cyl.center) / cyl.radius_m;
    const double depth = hits[k].first * c;
    const double light =
        view.gain * Incidence(dir, normal) * DistanceShade(depth);
    const cv::Vec3f base = cyl.material == Material::kRobot
                               ? kRobotDark
                               : cv::Vec3f(cyl.rgb[0], cyl.rgb[1], cyl.rgb[2]);
    int y0 = 0;
    int y1 = -1;
    Rows(0.0, cyl.height_m, depth, &y0, &y1);
    FillColumn(rgb, x, y0, y1, Shade(base, light));
  }
}

}  // namespace overwatch::sim
