#pragma once
// The world IPC: one Unix socket per robot, strict request/response, one request in flight.
//
//   request  = u8 Op, then the op's arguments
//   response = u8 Status, i64 sim time (ns) when the request was served, then
//              Status::kOk: the op's result;  otherwise: a string with the reason.
//
// Ops and their arguments -> results (field codecs below):
//   kHello      u32 version                       -> u32 version, string robot name
//   kSetCommand Twist2D                           -> nothing
//   kSetPan     u8 camera, f64 pan_rad            -> nothing
//   kSonar      -                                 -> SonarRing
//   kCompass    -                                 -> f64 yaw_rad
//   kOdometry   -                                 -> Odometry2D
//   kPan        u8 camera                         -> f64 pan_rad
//   kCamera     u8 camera                         -> CameraFrame
//   kLadar      -                                 -> LadarScan (zero ranges: robot has none)
//   kTruth      -                                 -> Truth
// (SonarRing, CameraFrame, LadarScan: the robot interface's types, overwatch/robot/sensors.hpp.)
// The numbers are part of the wire format: append new ops, never renumber.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "overwatch/nodes/backend/packed_frames.hpp"
#include "overwatch/nodes/world/wire.hpp"
#include "overwatch/robot/pose.hpp"
#include "overwatch/robot/sensors.hpp"

namespace overwatch::nodes::world {

inline constexpr std::uint32_t kProtocolVersion = 1;
inline constexpr std::size_t kMaxNameBytes = 64;
inline constexpr std::size_t kMaxReasonBytes = 512;
inline constexpr std::size_t kMaxLadarRanges = 8192;
inline constexpr int kMaxImageSide = 4096;

enum class Op : std::uint8_t {
  kHello = 1,
  kSetCommand = 2,
  kSetPan = 3,
  kSonar = 4,
  kCompass = 5,
  kOdometry = 6,
  kPan = 7,
  kCamera = 8,
  kLadar = 9,
  kTruth = 10,
};
std::string_view to_string(Op op);
std::optional<Op> OpFromByte(std::uint8_t byte);

enum class Status : std::uint8_t { kOk = 0, kBadRequest = 1, kFailed = 2 };
std::string_view to_string(Status status);

// What only the simulator knows about a robot (a copy of sim::GroundTruth, so that clients of
// the IPC need not include the simulator).
struct Truth {
  Pose2D pose;
  Twist2D velocity;       // actual body velocity
  double distance_m = 0;  // path length driven
  int collisions = 0;
};

// The fixed part of every response.
struct ResponseHeader {
  Status status = Status::kOk;
  std::int64_t sim_time_ns = 0;
};

// Field codecs. Get* throw wire::WireError on truncated or out-of-range data.
void Put(wire::Encoder& e, const Pose2D& v);
void Put(wire::Encoder& e, const Twist2D& v);
void Put(wire::Encoder& e, const Odometry2D& v);
void Put(wire::Encoder& e, const robot::SonarRing& v);
void Put(wire::Encoder& e, const robot::CameraFrame& v);  // rgb must be CV_8UC3 or empty
void Put(wire::Encoder& e, const robot::LadarScan& v);
void Put(wire::Encoder& e, const Truth& v);
Pose2D GetPose(wire::Decoder& d);
Twist2D GetTwist(wire::Decoder& d);
Odometry2D GetOdometry(wire::Decoder& d);
robot::SonarRing GetSonar(wire::Decoder& d);
robot::CameraFrame GetCameraFrame(wire::Decoder& d);  // owns its pixels
// The same frame with its pixels copied as packed RGB bytes into rgb (resized to fit).
PackedFrameInfo GetPackedFrame(wire::Decoder& d, std::vector<std::uint8_t>& rgb);
robot::LadarScan GetLadar(wire::Decoder& d);
Truth GetTruth(wire::Decoder& d);

// Camera index on the wire; throws WireError unless 0 <= index < robot::kNumCameras.
int GetCamera(wire::Decoder& d);

// Response framing.
// reuse: storage for the response (Encoder(Bytes)).
wire::Encoder BeginResponse(Status status, std::int64_t sim_time_ns, wire::Bytes reuse = {});
wire::Bytes ErrorResponse(Status status, std::int64_t sim_time_ns, std::string_view reason);
ResponseHeader GetResponseHeader(wire::Decoder& d);

}  // namespace overwatch::nodes::world
