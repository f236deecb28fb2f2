#include "overwatch/nodes/world/world_client.hpp"

#include <utility>

namespace overwatch::nodes::world {
namespace {

UnixSocket ConnectOrThrow(const std::string& path) {
  try {
    return UnixSocket::Connect(path);
  } catch (const SocketError& e) {
    throw robot::RobotError(e.what());
  }
}

wire::Bytes Request(Op op) {
  wire::Encoder e;
  e.U8(static_cast<std::uint8_t>(op));
  return e.Take();
}

wire::Bytes CameraRequest(Op op, int camera) {
  wire::Encoder e;
  e.U8(static_cast<std::uint8_t>(op));
  e.U8(static_cast<std::uint8_t>(camera));
  return e.Take();
}

struct Nothing {};

}  // namespace

template <typename Decode>
auto WorldClient::Call(const wire::Bytes& request, Decode&& decode) {
  const std::string op(to_string(static_cast<Op>(request.at(0))));
  const std::string where = "world at '" + path_ + "', " + op + ": ";
  try {
    socket_.SendFrame(request);
    const std::optional<std::size_t> length = socket_.ReceiveFrameInto(response_, timeout_);
    if (!length) throw robot::RobotError(where + "the world closed the connection");
    wire::Decoder d(response_.data(), *length);
    const ResponseHeader header = GetResponseHeader(d);
    if (header.status != Status::kOk) {
      throw robot::RobotError(where + std::string(to_string(header.status)) + ": " +
                         d.String(kMaxReasonBytes));
    }
    using Value = decltype(decode(d));
    robot::Stamped<Value> result;
    result.value = decode(d);
    result.stamp_ns = header.sim_time_ns;
    d.ExpectEnd();
    return result;
  } catch (const SocketError& e) {
    throw robot::RobotError(where + e.what());
  } catch (const wire::WireError& e) {
    throw robot::RobotError(where + "malformed response: " + e.what());
  }
}

WorldClient::WorldClient(const std::string& socket_path, std::chrono::milliseconds timeout)
    : path_(socket_path), timeout_(timeout), socket_(ConnectOrThrow(socket_path)) {
  wire::Encoder e;
  e.U8(static_cast<std::uint8_t>(Op::kHello));
  e.U32(kProtocolVersion);
  const auto hello = Call(e.Take(), [](wire::Decoder& d) {
    const std::uint32_t version = d.U32();
    return std::make_pair(version, d.String(kMaxNameBytes));
  });
  if (hello.value.first != kProtocolVersion) {
    throw robot::RobotError("world at '" + path_ + "' speaks protocol " +
                       std::to_string(hello.value.first) + ", this client " +
                       std::to_string(kProtocolVersion));
  }
  robot_ = hello.value.second;
}

std::int64_t WorldClient::SetCommand(const Twist2D& cmd) {
  wire::Encoder e;
  e.U8(static_cast<std::uint8_t>(Op::kSetCommand));
  Put(e, cmd);
  return Call(e.Take(), [](wire::Decoder&) { return Nothing{}; }).stamp_ns;
}

std::int64_t WorldClient::SetPan(int camera, double pan_rad) {
  wire::Encoder e;
  e.U8(static_cast<std::uint8_t>(Op::kSetPan));
  e.U8(static_cast<std::uint8_t>(camera));
  e.F64(pan_rad);
  return Call(e.Take(), [](wire::Decoder&) { return Nothing{}; }).stamp_ns;
}

robot::Stamped<double> WorldClient::Pan(int camera) {
  return Call(CameraRequest(Op::kPan, camera), [](wire::Decoder& d) { return d.F64(); });
}

robot::Stamped<robot::SonarRing> WorldClient::Sonar() {
  return Call(Request(Op::kSonar), [](wire::Decoder& d) { return GetSonar(d); });
}

robot::Stamped<double> WorldClient::Compass() {
  return Call(Request(Op::kCompass), [](wire::Decoder& d) { return d.F64(); });
}

robot::Stamped<Odometry2D> WorldClient::Odometry() {
  return Call(Request(Op::kOdometry), [](wire::Decoder& d) { return GetOdometry(d); });
}

robot::CameraFrame WorldClient::Camera(int camera) {
  return Call(CameraRequest(Op::kCamera, camera),
              [](wire::Decoder& d) { return GetCameraFrame(d); }).value;
}

PackedFrameInfo WorldClient::PackedCamera(int camera, std::vector<std::uint8_t>& rgb) {
  return Call(CameraRequest(Op::kCamera, camera),
              [&rgb](wire::Decoder& d) { return GetPackedFrame(d, rgb); }).value;
}

robot::Stamped<robot::LadarScan> WorldClient::Ladar() {
  return Call(Request(Op::kLadar), [](wire::Decoder& d) { return GetLadar(d); });
}

robot::Stamped<Truth> WorldClient::GetTruth() {
  return Call(Request(Op::kTruth), [](wire::Decoder& d) { return world::GetTruth(d); });
}

}  // namespace overwatch::nodes::world
