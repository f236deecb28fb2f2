#pragma once
// Serves a sim::World to the robots' bridges: one listening Unix socket per robot at
// <socket_dir>/<robot>.sock, at most one bridge per robot, strict request/response
// (protocol.hpp), each request served onto that robot's sim::SimulatedRobot. Single-threaded:
// the owner calls Serve() between physics steps, so requests see a consistent world.
//
// Safety contract: the moment a robot's bridge goes away (closes, crashes, sends a malformed
// frame or stalls mid-frame), that robot's command is set to zero.
#include <poll.h>

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "overwatch/nodes/world/unix_socket.hpp"
#include "overwatch/sim/simulated_robot.hpp"
#include "overwatch/sim/world.hpp"

namespace overwatch::nodes::world {

class WorldServer {
 public:
  // `world` is borrowed and must outlive the server. Creates socket_dir when missing. Throws
  // SocketError when a socket cannot be bound.
  WorldServer(sim::World& world, const std::string& socket_dir);

  // Waits at most `timeout` for a connection or a request, then serves everything pending.
  // Returns true when wake_fd (if >= 0) became readable; it is not read.
  bool Serve(std::chrono::milliseconds timeout, int wake_fd = -1);

  std::string socket_path(const std::string& robot) const;
  bool connected(const std::string& robot) const;
  bool all_connected() const;
  // How many bridges have disconnected so far (each one zeroed its robot's command).
  int disconnects() const { return disconnects_; }

 private:
  struct Robot {
    std::string name;
    std::unique_ptr<UnixListener> listener;
    std::optional<UnixSocket> bridge;
    std::unique_ptr<sim::SimulatedRobot> body;  // what the bridge's requests reach
    wire::Bytes response;  // the last response's storage, reused for the next one
  };
  void AcceptOn(const std::string& name, Robot& robot);
  void ServeRequest(const std::string& name, Robot& robot);
  void Drop(const std::string& name, Robot& robot, const std::string& why);

  sim::World& world_;
  std::map<std::string, Robot> robots_;  // node-based: the Robot* below stay valid
  std::vector<pollfd> poll_fds_;
  std::vector<std::pair<Robot*, bool>> poll_who_;
  int disconnects_ = 0;
};

}  // namespace overwatch::nodes::world
