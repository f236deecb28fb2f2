#include "overwatch/nodes/world/world_server.hpp"

#include <spdlog/spdlog.h>

#include <poll.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "overwatch/nodes/world/protocol.hpp"
#include "overwatch/nodes/world/world_dispatch.hpp"

namespace overwatch::nodes::world {
namespace {

// A bridge that starts a frame must finish it within this time or it is dropped.
constexpr std::chrono::milliseconds kFrameTimeout{500};

}  // namespace

WorldServer::WorldServer(sim::World& world, const std::string& socket_dir) : world_(world) {
  std::error_code ec;
  std::filesystem::create_directories(socket_dir, ec);
  if (ec) throw SocketError("cannot create socket directory '" + socket_dir + "': " + ec.message());
  for (const std::string& name : world_.robot_names()) {
    Robot r;
    r.name = name;
    r.listener = std::make_unique<UnixListener>(socket_dir + "/" + name + ".sock");
    r.body = std::make_unique<sim::SimulatedRobot>(world_, name);
    robots_.emplace(name, std::move(r));
  }
}

std::string WorldServer::socket_path(const std::string& robot) const {
  return robots_.at(robot).listener->path();
}

bool WorldServer::connected(const std::string& robot) const {
  return robots_.at(robot).bridge.has_value();
}

bool WorldServer::all_connected() const {
  for (const auto& [name, r] : robots_) {
    if (!r.bridge) return false;
  }
  return true;
}

bool WorldServer::Serve(std::chrono::milliseconds timeout, int wake_fd) {
  // Rebuilt each call (a bridge may have come or gone), in storage kept between calls.
  std::vector<pollfd>& fds = poll_fds_;
  std::vector<std::pair<Robot*, bool>>& who = poll_who_;  // (robot, is_listener) per fds entry
  fds.clear();
  who.clear();
  for (auto& [name, r] : robots_) {
    fds.push_back({r.listener->fd(), POLLIN, 0});
    who.emplace_back(&r, true);
    if (r.bridge) {
      fds.push_back({r.bridge->fd(), POLLIN, 0});
      who.emplace_back(&r, false);
    }
  }
  if (wake_fd >= 0) fds.push_back({wake_fd, POLLIN, 0});
  const int n = ::poll(fds.data(), fds.size(), static_cast<int>(timeout.count()));
  if (n < 0 && errno != EINTR) throw SocketError(std::string("poll: ") + std::strerror(errno));
  if (n <= 0) return false;
  for (std::size_t i = 0; i < who.size(); ++i) {
    if (fds[i].revents == 0) continue;
    Robot& r = *who[i].first;
    if (who[i].second) {
      AcceptOn(r.name, r);
    } else if (r.bridge) {
      ServeRequest(r.name, r);
    }
  }
  return wake_fd >= 0 && (fds.back().revents & POLLIN) != 0;
}

void WorldServer::AcceptOn(const std::string& name, Robot& robot) {
  std::optional<UnixSocket> socket = robot.listener->Accept();
  if (!socket) return;
  if (robot.bridge) {
    // Answer the newcomer's hello with the reason, then hang up on it.
    try {
      socket->SendFrame(ErrorResponse(Status::kFailed, world_.time_ns(),
                                      "robot " + name + " already has a bridge"));
    } catch (const SocketError&) {
    }
    return;
  }
  robot.bridge = std::move(socket);
}

void WorldServer::ServeRequest(const std::string& name, Robot& robot) {
  try {
    std::optional<wire::Bytes> request = robot.bridge->ReceiveFrame(kFrameTimeout);
    if (!request) {
      Drop(name, robot, "bridge closed its connection");
      return;
    }
    robot.response = Dispatch(*robot.body, *request, std::move(robot.response));
    robot.bridge->SendFrame(robot.response);
  } catch (const SocketError& e) {
    Drop(name, robot, e.what());
  }
}

void WorldServer::Drop(const std::string& name, Robot& robot, const std::string& why) {
  robot.bridge.reset();
  robot.body->Stop();
  ++disconnects_;
  spdlog::warn("{}: {}; robot stopped", name, why);
}

}  // namespace overwatch::nodes::world
