#pragma once
// Typed client of one robot's world socket (protocol.hpp). Blocking, one request at a time.
// Every call returns the sim time at which the world served it.
#include <chrono>
#include <string>

#include "overwatch/robot/robot.hpp"
#include "overwatch/nodes/world/protocol.hpp"
#include "overwatch/nodes/world/unix_socket.hpp"

namespace overwatch::nodes::world {

class WorldClient {
 public:
  // Connects to socket_path and says hello. Throws robot::RobotError when nobody listens there, the
  // world speaks another protocol version, or the socket already serves another bridge.
  explicit WorldClient(const std::string& socket_path,
                       std::chrono::milliseconds timeout = std::chrono::seconds(5));

  const std::string& robot() const { return robot_; }

  std::int64_t SetCommand(const Twist2D& cmd);
  std::int64_t SetPan(int camera, double pan_rad);
  robot::Stamped<double> Pan(int camera);
  robot::Stamped<robot::SonarRing> Sonar();
  robot::Stamped<double> Compass();
  robot::Stamped<Odometry2D> Odometry();
  robot::CameraFrame Camera(int camera);
  // The same request, the pixels packed into rgb (PackedFrameSource).
  PackedFrameInfo PackedCamera(int camera, std::vector<std::uint8_t>& rgb);
  robot::Stamped<robot::LadarScan> Ladar();
  robot::Stamped<Truth> GetTruth();

 private:
  // Sends the request, checks the response header and decodes the result with `decode`
  // (called with a wire::Decoder positioned after the header). Throws robot::RobotError on a lost
  // connection, a timeout, a non-OK status or a malformed response.
  template <typename Decode>
  auto Call(const wire::Bytes& request, Decode&& decode);

  std::string path_;
  std::chrono::milliseconds timeout_;
  UnixSocket socket_;
  std::string robot_;
  wire::Bytes response_;  // every response is received here (it only grows)
};

}  // namespace overwatch::nodes::world
