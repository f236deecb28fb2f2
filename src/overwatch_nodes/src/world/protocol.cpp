#include "overwatch/nodes/world/protocol.hpp"

#include <cmath>
#include <cstring>

namespace overwatch::nodes::world {

std::string_view to_string(Op op) {
  switch (op) {
    case Op::kHello: return "HELLO";
    case Op::kSetCommand: return "SET_COMMAND";
    case Op::kSetPan: return "SET_PAN";
    case Op::kSonar: return "SONAR";
    case Op::kCompass: return "COMPASS";
    case Op::kOdometry: return "ODOMETRY";
    case Op::kPan: return "PAN";
    case Op::kCamera: return "CAMERA";
    case Op::kLadar: return "LADAR";
    case Op::kTruth: return "TRUTH";
  }
  return "?";
}

std::optional<Op> OpFromByte(std::uint8_t byte) {
  if (byte < static_cast<std::uint8_t>(Op::kHello) || byte > static_cast<std::uint8_t>(Op::kTruth)) {
    return std::nullopt;
  }
  return static_cast<Op>(byte);
}

std::string_view to_string(Status status) {
  switch (status) {
    case Status::kOk: return "OK";
    case Status::kBadRequest: return "BAD_REQUEST";
    case Status::kFailed: return "FAILED";
  }
  return "?";
}

void Put(wire::Encoder& e, const Pose2D& v) {
  e.F64(v.x_m);
  e.F64(v.y_m);
  e.F64(v.yaw_rad);
}

void Put(wire::Encoder& e, const Twist2D& v) {
  e.F64(v.linear_mps);
  e.F64(v.angular_radps);
}

void Put(wire::Encoder& e, const Odometry2D& v) {
  Put(e, v.pose);
  Put(e, v.velocity);
}

void Put(wire::Encoder& e, const robot::SonarRing& v) {
  for (double r : v) e.F64(r);
}

void Put(wire::Encoder& e, const robot::CameraFrame& v) {
  e.I64(v.stamp_ns);
  e.F64(v.pan_rad);
  const cv::Mat rgb = v.rgb.isContinuous() ? v.rgb : v.rgb.clone();
  e.I32(rgb.rows);
  e.I32(rgb.cols);
  e.Blob(rgb.data, rgb.total() * rgb.elemSize());
}

void Put(wire::Encoder& e, const robot::LadarScan& v) {
  e.F64(v.angle_min_rad);
  e.F64(v.angle_increment_rad);
  e.F64(v.range_max_m);
  e.Blob(v.ranges_m.data(), v.ranges_m.size() * sizeof(float));
}

void Put(wire::Encoder& e, const Truth& v) {
  Put(e, v.pose);
  Put(e, v.velocity);
  e.F64(v.distance_m);
  e.I32(v.collisions);
}

Pose2D GetPose(wire::Decoder& d) {
  Pose2D p;
  p.x_m = d.F64();
  p.y_m = d.F64();
  p.yaw_rad = d.F64();
  return p;
}

Twist2D GetTwist(wire::Decoder& d) {
  Twist2D t;
  t.linear_mps = d.F64();
  t.angular_radps = d.F64();
  return t;
}

Odometry2D GetOdometry(wire::Decoder& d) {
  Odometry2D o;
  o.pose = GetPose(d);
  o.velocity = GetTwist(d);
  return o;
}

robot::SonarRing GetSonar(wire::Decoder& d) {
  robot::SonarRing ring{};
  for (double& r : ring) r = d.F64();
  return ring;
}

PackedFrameInfo GetPackedFrame(wire::Decoder& d, std::vector<std::uint8_t>& rgb) {
  PackedFrameInfo f;
  f.stamp_ns = d.I64();
  f.pan_rad = d.F64();
  f.rows = d.I32();
  f.cols = d.I32();
  if (f.rows < 0 || f.cols < 0 || f.rows > kMaxImageSide || f.cols > kMaxImageSide) {
    throw wire::WireError("image size " + std::to_string(f.rows) + "x" + std::to_string(f.cols) +
                          " out of range");
  }
  const std::size_t expected =
      static_cast<std::size_t>(f.rows) * static_cast<std::size_t>(f.cols) * 3;
  const std::string_view pixels = d.Blob(expected);
  if (pixels.size() != expected) throw wire::WireError("image pixel count does not match its size");
  rgb.resize(expected);  // keeps the capacity: nothing allocated for a frame of the same size
  if (expected > 0) std::memcpy(rgb.data(), pixels.data(), expected);
  return f;
}

robot::CameraFrame GetCameraFrame(wire::Decoder& d) {
  robot::CameraFrame f;
  f.stamp_ns = d.I64();
  f.pan_rad = d.F64();
  const std::int32_t rows = d.I32();
  const std::int32_t cols = d.I32();
  if (rows < 0 || cols < 0 || rows > kMaxImageSide || cols > kMaxImageSide) {
    throw wire::WireError("image size " + std::to_string(rows) + "x" + std::to_string(cols) +
                          " out of range");
  }
  const std::size_t expected = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) * 3;
  const std::string_view pixels = d.Blob(expected);
  if (pixels.size() != expected) throw wire::WireError("image pixel count does not match its size");
  f.rgb.create(rows, cols, CV_8UC3);
  if (expected > 0) std::memcpy(f.rgb.data, pixels.data(), expected);
  return f;
}

robot::LadarScan GetLadar(wire::Decoder& d) {
  robot::LadarScan s;
  s.angle_min_rad = d.F64();
  s.angle_increment_rad = d.F64();
  s.range_max_m = d.F64();
  const std::string_view raw = d.Blob(kMaxLadarRanges * sizeof(float));
  if (raw.size() % sizeof(float) != 0) throw wire::WireError("LADAR ranges not a whole number of floats");
  s.ranges_m.resize(raw.size() / sizeof(float));
  if (!raw.empty()) std::memcpy(s.ranges_m.data(), raw.data(), raw.size());
  return s;
}

Truth GetTruth(wire::Decoder& d) {
  Truth t;
  t.pose = GetPose(d);
  t.velocity = GetTwist(d);
  t.distance_m = d.F64();
  t.collisions = d.I32();
  return t;
}

int GetCamera(wire::Decoder& d) {
  const std::uint8_t camera = d.U8();
  if (camera >= robot::kNumCameras) {
    throw wire::WireError("camera " + std::to_string(camera) + " out of range [0, " +
                          std::to_string(robot::kNumCameras - 1) + "]");
  }
  return camera;
}

wire::Encoder BeginResponse(Status status, std::int64_t sim_time_ns, wire::Bytes reuse) {
  wire::Encoder e(std::move(reuse));
  e.U8(static_cast<std::uint8_t>(status));
  e.I64(sim_time_ns);
  return e;
}

wire::Bytes ErrorResponse(Status status, std::int64_t sim_time_ns, std::string_view reason) {
  wire::Encoder e = BeginResponse(status, sim_time_ns);
  e.String(reason.substr(0, kMaxReasonBytes));
  return e.Take();
}

ResponseHeader GetResponseHeader(wire::Decoder& d) {
  ResponseHeader h;
  const std::uint8_t status = d.U8();
  if (status > static_cast<std::uint8_t>(Status::kFailed)) {
    throw wire::WireError("unknown response status " + std::to_string(status));
  }
  h.status = static_cast<Status>(status);
  h.sim_time_ns = d.I64();
  return h;
}

}  // namespace overwatch::nodes::world
