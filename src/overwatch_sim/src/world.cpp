#include "overwatch/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "camera_renderer.hpp"
#include "geometry2d.hpp"
#include "intruder_motion.hpp"
#include "range_sensors.hpp"
#include "rng.hpp"
#include "robot_base.hpp"
#include "scene.hpp"

namespace overwatch::sim {
namespace {

// Stream ids for StreamSeed: robot i uses kRobotStreams * (i + 1) + one of these.
enum Stream : std::uint64_t { kOdometry, kSonar, kCompass, kLadar, kCamera0, kCamera1, kLighting };
constexpr std::uint64_t kRobotStreams = 16;
constexpr std::uint64_t kNoiseBankStream = 1;

struct RobotSim {
  std::string name;
  robot::RobotConfig config;
  RobotBase base;
  CameraRenderer renderer;  // this robot's cameras (noise bank: the run's, shared by all)
  std::array<double, robot::kNumCameras> pan{};
  std::array<double, robot::kNumCameras> pan_target{};
  std::array<double, robot::kNumCameras> gain{};        // per-run camera gain
  std::array<double, robot::kNumCameras> gain_phase{};  // drift phase, radians
  std::mt19937_64 sonar_rng;
  std::mt19937_64 compass_rng;
  std::mt19937_64 ladar_rng;
  std::array<std::mt19937_64, robot::kNumCameras> camera_rng;
};

std::uint64_t RobotStream(std::size_t robot, Stream s) { return kRobotStreams * (robot + 1) + s; }

}  // namespace

struct World::Impl {
  Impl(const Arena& a, const SimOptions& o, const robot::RobotConfigs& configs, std::uint64_t seed)
      : arena(a), options(o), scene(a) {
    for (std::size_t i = 0; i < arena.robots.size(); ++i) {
      AddRobot(i, configs.For(arena.robots[i].name), seed);
    }
    for (const Intruder& in : arena.intruders) {
      scene.cylinders().push_back(
          {in.path.front(), in.radius_m, in.height_m, in.rgb, Material::kIntruder, -1});
    }
    CheckStarts();
  }

  void AddRobot(std::size_t i, const robot::RobotConfig& config, std::uint64_t seed) {
    const RobotStart& start = arena.robots[i];
    RobotSim r{start.name,
               config,
               RobotBase(static_cast<int>(i), start.pose, config.base,
                         options.physics.contact_margin_m, options.odometry,
                         StreamSeed(seed, RobotStream(i, kOdometry))),
               CameraRenderer(arena, RenderOptions(config.camera, options.camera),
                              StreamSeed(seed, kNoiseBankStream)),
               {}, {}, {}, {},
               std::mt19937_64(StreamSeed(seed, RobotStream(i, kSonar))),
               std::mt19937_64(StreamSeed(seed, RobotStream(i, kCompass))),
               std::mt19937_64(StreamSeed(seed, RobotStream(i, kLadar))),
               {std::mt19937_64(StreamSeed(seed, RobotStream(i, kCamera0))),
                std::mt19937_64(StreamSeed(seed, RobotStream(i, kCamera1)))}};
    std::mt19937_64 lighting(StreamSeed(seed, RobotStream(i, kLighting)));
    for (int c = 0; c < robot::kNumCameras; ++c) {
      const double spread = options.camera.gain_spread;
      r.gain[c] = spread > 0 ? Uniform(lighting, 1.0 - spread, 1.0 + spread) : 1.0;
      r.gain_phase[c] = Uniform(lighting, 0.0, 2.0 * geo::kPi);
    }
    robots.push_back(std::move(r));
    scene.cylinders().push_back({start.pose.position(), config.base.radius_m,
                                 config.base.height_m, {}, Material::kRobot,
                                 static_cast<int>(i)});
  }

  void CheckStarts() const {
    for (const RobotSim& r : robots) {
      const double clearance = scene.Clearance(r.base.pose().position(), IndexOf(r.name));
      if (clearance <= r.config.base.radius_m + options.physics.contact_margin_m) {
        throw std::invalid_argument("World: robot " + r.name + " starts " +
                                    std::to_string(clearance) +
                                    " m from a wall or robot, inside base.radius_m + margin");
      }
    }
  }

  int IndexOf(const std::string& name) const {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (robots[i].name == name) return static_cast<int>(i);
    }
    throw std::out_of_range("World: unknown robot '" + name + "'");
  }
  RobotSim& Find(const std::string& name) { return robots[static_cast<std::size_t>(IndexOf(name))]; }
  const RobotSim& Find(const std::string& name) const {
    return robots[static_cast<std::size_t>(IndexOf(name))];
  }

  static void CheckCamera(int camera) {
    if (camera < 0 || camera >= robot::kNumCameras) {
      throw std::out_of_range("World: camera index " + std::to_string(camera) + " not in [0, 1]");
    }
  }

  void MoveIntruders(double time_s) {
    const std::size_t first = robots.size();
    for (std::size_t k = 0; k < arena.intruders.size(); ++k) {
      scene.cylinders()[first + k].center = IntruderPosition(arena.intruders[k], time_s);
    }
  }

  static void MovePans(RobotSim& r, double dt_s) {
    const double max_delta = r.config.camera.pan_rate_radps * dt_s;
    for (int c = 0; c < robot::kNumCameras; ++c) {
      r.pan[c] += std::clamp(r.pan_target[c] - r.pan[c], -max_delta, max_delta);
    }
  }

  void SubStep(double dt_s, double end_time_s) {
    MoveIntruders(end_time_s);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      robots[i].base.SubStep(dt_s, scene);
      scene.cylinders()[i].center = robots[i].base.pose().position();
      MovePans(robots[i], dt_s);
    }
  }

  CameraView View(const RobotSim& r, int index, int camera) const {
    const Pose2D& p = r.base.pose();
    const double side = camera == 0 ? 1.0 : -1.0;
    CameraView view;
    view.position = geo::BodyToWorld(
        p.position(), p.yaw_rad,
        {r.config.camera.mount_forward_m, side * r.config.camera.lateral_offset_m});
    view.yaw_rad = p.yaw_rad + r.pan[camera];
    view.robot = index;
    const double t = static_cast<double>(time_ns) * 1e-9;
    view.gain = r.gain[camera] *
                (1.0 + options.camera.gain_drift_amplitude *
                           std::sin(2.0 * geo::kPi * t / options.camera.gain_drift_period_s +
                                    r.gain_phase[camera]));
    return view;
  }

  Arena arena;
  SimOptions options;
  Scene scene;
  std::vector<RobotSim> robots;
  std::int64_t time_ns = 0;
};

World::World(const Arena& arena, const SimOptions& options, const robot::RobotConfigs& robots,
             std::uint64_t seed) {
  options.Validate();
  ArenaRules rules;
  rules.robot_clearance_m = 0;
  for (const RobotStart& start : arena.robots) {
    const robot::RobotConfig& config = robots.For(start.name);
    config.Validate();
    rules.robot_clearance_m = std::max(rules.robot_clearance_m, config.base.radius_m);
  }
  try {
    ValidateArena(arena, rules);
  } catch (const ArenaError& e) {
    throw std::invalid_argument(std::string("World: ") + e.what());
  }
  impl_ = std::make_unique<Impl>(arena, options, robots, seed);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

std::vector<std::string> World::robot_names() const {
  std::vector<std::string> names;
  for (const RobotSim& r : impl_->robots) names.push_back(r.name);
  return names;
}

double World::time_s() const { return static_cast<double>(impl_->time_ns) * 1e-9; }
std::int64_t World::time_ns() const { return impl_->time_ns; }
const Arena& World::arena() const { return impl_->arena; }
const SimOptions& World::options() const { return impl_->options; }
const robot::RobotConfig& World::robot_config(const std::string& robot) const {
  return impl_->Find(robot).config;
}

void World::Step(double dt_s) {
  if (!(dt_s >= 0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("World::Step: dt_s must be finite and >= 0");
  }
  const std::int64_t start_ns = impl_->time_ns;
  const std::int64_t end_ns = start_ns + std::llround(dt_s * 1e9);
  const int n = static_cast<int>(std::ceil(dt_s / impl_->options.physics.max_substep_s - 1e-9));
  for (int k = 1; k <= n; ++k) {
    const double t_end = static_cast<double>(start_ns) * 1e-9 + dt_s * k / n;
    impl_->SubStep(dt_s / n, t_end);
  }
  impl_->time_ns = end_ns;
}

void World::SetCommand(const std::string& robot, const Twist2D& cmd) {
  impl_->Find(robot).base.SetCommand(cmd);
}

void World::SetPan(const std::string& robot, int camera, double pan_rad) {
  Impl::CheckCamera(camera);
  const double target = std::isfinite(pan_rad) ? pan_rad : 0.0;
  RobotSim& r = impl_->Find(robot);
  r.pan_target[camera] =
      std::clamp(target, r.config.camera.pan_min_rad, r.config.camera.pan_max_rad);
}

double World::Pan(const std::string& robot, int camera) const {
  Impl::CheckCamera(camera);
  return impl_->Find(robot).pan[camera];
}

robot::SonarRing World::Sonar(const std::string& robot) {
  const int index = impl_->IndexOf(robot);
  RobotSim& r = impl_->robots[static_cast<std::size_t>(index)];
  return ReadSonar(impl_->scene, r.base.pose(), index, r.config.sonar, impl_->options.sonar,
                   r.sonar_rng);
}

double World::Compass(const std::string& robot) {
  RobotSim& r = impl_->Find(robot);
  return geo::WrapAngle(r.base.pose().yaw_rad +
                        Gauss(r.compass_rng, impl_->options.compass.noise_sigma_rad));
}

Odometry2D World::Odometry(const std::string& robot) const {
  return impl_->Find(robot).base.odometry();
}

robot::CameraFrame World::RenderCamera(const std::string& robot, int camera) {
  robot::CameraFrame frame;
  RenderCameraInto(robot, camera, frame);
  return frame;
}

void World::RenderCameraInto(const std::string& robot, int camera, robot::CameraFrame& frame) {
  Impl::CheckCamera(camera);
  const int index = impl_->IndexOf(robot);
  RobotSim& r = impl_->robots[static_cast<std::size_t>(index)];
  CameraView view = impl_->View(r, index, camera);
  std::uniform_int_distribution<int> offset(0, CameraRenderer::kNoiseMargin - 1);
  view.noise_dx = offset(r.camera_rng[camera]);
  view.noise_dy = offset(r.camera_rng[camera]);
  r.renderer.Render(impl_->scene, view, frame.rgb);
  frame.stamp_ns = impl_->time_ns;
  frame.pan_rad = r.pan[camera];
}

robot::LadarScan World::Ladar(const std::string& robot) {
  const int index = impl_->IndexOf(robot);
  RobotSim& r = impl_->robots[static_cast<std::size_t>(index)];
  return ReadLadar(impl_->scene, r.base.pose(), index, r.config.ladar, impl_->options.ladar,
                   r.ladar_rng);
}

GroundTruth World::Truth(const std::string& robot) const {
  const RobotBase& b = impl_->Find(robot).base;
  return {b.pose(), b.velocity(), b.distance_m(), b.collisions()};
}

Pose2D World::CameraPose(const std::string& robot, int camera) const {
  Impl::CheckCamera(camera);
  const int index = impl_->IndexOf(robot);
  const CameraView view = impl_->View(impl_->robots[static_cast<std::size_t>(index)], index, camera);
  return {view.position.x(), view.position.y(), geo::WrapAngle(view.yaw_rad)};
}

std::vector<Eigen::Vector2d> World::IntruderPositions() const {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t k = 0; k < impl_->arena.intruders.size(); ++k) {
    out.push_back(impl_->scene.cylinders()[impl_->robots.size() + k].center);
  }
  return out;
}

double World::CameraFocalPx(const std::string& robot) const {
  return impl_->Find(robot).renderer.focal_px();
}

}  // namespace overwatch::sim
