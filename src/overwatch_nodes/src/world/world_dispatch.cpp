#include "overwatch/nodes/world/world_dispatch.hpp"

#include <cmath>
#include <optional>

#include "overwatch/nodes/world/protocol.hpp"

namespace overwatch::nodes::world {
namespace {

Truth ToTruth(const sim::GroundTruth& g) {
  Truth t;
  t.pose = g.pose;
  t.velocity = g.velocity;
  t.distance_m = g.distance_m;
  t.collisions = g.collisions;
  return t;
}

double FiniteOrThrow(double v, const char* what) {
  if (!std::isfinite(v)) throw wire::WireError(std::string(what) + " is not finite");
  return v;
}

// Appends the op's result to `out`; throws WireError for malformed arguments.
void Serve(sim::SimulatedRobot& robot, Op op, wire::Decoder& in, wire::Encoder& out) {
  switch (op) {
    case Op::kHello: {
      const std::uint32_t version = in.U32();
      if (version != kProtocolVersion) {
        throw wire::WireError("protocol version " + std::to_string(version) + " unsupported");
      }
      in.ExpectEnd();  // found by fuzzing: a HELLO with trailing bytes was served
      out.U32(kProtocolVersion);
      out.String(robot.name());
      return;
    }
    case Op::kSetCommand: {
      Twist2D cmd = GetTwist(in);
      FiniteOrThrow(cmd.linear_mps, "linear_mps");
      FiniteOrThrow(cmd.angular_radps, "angular_radps");
      in.ExpectEnd();
      robot.SetCommand(cmd);
      return;
    }
    case Op::kSetPan: {
      const int camera = GetCamera(in);
      const double pan = FiniteOrThrow(in.F64(), "pan_rad");
      in.ExpectEnd();
      robot.SetPan(camera, pan);
      return;
    }
    case Op::kPan: {
      const int camera = GetCamera(in);
      in.ExpectEnd();
      out.F64(robot.ReadPan(camera).value);
      return;
    }
    case Op::kCamera: {
      const int camera = GetCamera(in);
      in.ExpectEnd();
      Put(out, robot.GrabFrame(camera));
      return;
    }
    case Op::kSonar: in.ExpectEnd(); Put(out, robot.ReadSonar().value); return;
    case Op::kCompass: in.ExpectEnd(); out.F64(robot.ReadCompass().value); return;
    case Op::kOdometry: in.ExpectEnd(); Put(out, robot.ReadOdometry().value); return;
    case Op::kLadar: {  // a robot without a LADAR answers a scan without ranges
      in.ExpectEnd();
      const std::optional<robot::Stamped<robot::LadarScan>> scan = robot.ReadLadar();
      Put(out, scan ? scan->value : robot::LadarScan{});
      return;
    }
    case Op::kTruth: in.ExpectEnd(); Put(out, ToTruth(robot.Truth())); return;
  }
}

}  // namespace

wire::Bytes Dispatch(sim::SimulatedRobot& robot, const wire::Bytes& request, wire::Bytes reuse) {
  const std::int64_t now_ns = robot.now_ns();
  if (request.empty()) return ErrorResponse(Status::kBadRequest, now_ns, "empty request");
  const std::optional<Op> op = OpFromByte(request[0]);
  if (!op) {
    return ErrorResponse(Status::kBadRequest, now_ns,
                         "unknown op " + std::to_string(static_cast<int>(request[0])));
  }
  wire::Decoder in(request.data() + 1, request.size() - 1);
  wire::Encoder out = BeginResponse(Status::kOk, now_ns, std::move(reuse));
  try {
    Serve(robot, *op, in, out);
    return out.Take();
  } catch (const wire::WireError& e) {
    return ErrorResponse(Status::kBadRequest, now_ns, std::string(to_string(*op)) + ": " + e.what());
  } catch (const std::exception& e) {
    return ErrorResponse(Status::kFailed, now_ns, std::string(to_string(*op)) + ": " + e.what());
  }
}

}  // namespace overwatch::nodes::world
