// The world IPC request dispatcher (world_dispatch.hpp, protocol.hpp) on any frames.
// Input: frames, each a u16 little-endian length then that many bytes (a last, short frame
// takes what is left), served in order for robot r4 of a fresh lab World, 50 ms of sim time
// apart. The contract, per frame: a response that decodes with the client's decoders to the
// end of the frame; kOk exactly when the request is well formed (checked here by an independent
// reading of protocol.hpp: a known op, exactly its argument bytes, camera 0 or 1, finite
// numbers, version 1), otherwise kBadRequest with a one-line reason; kFailed never (the robot
// exists and every argument was checked); and for kOk, the result of the op.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

#include "fuzz_check.hpp"
#include "overwatch/nodes/world/protocol.hpp"
#include "overwatch/nodes/world/world_dispatch.hpp"
#include "overwatch/sim/arena.hpp"
#include "overwatch/sim/simulated_robot.hpp"
#include "overwatch/sim/world.hpp"
#include "sim_checks.hpp"

namespace {

using namespace overwatch;
using namespace overwatch::nodes::world;
namespace wire = overwatch::nodes::wire;

double F64At(const wire::Bytes& b, std::size_t at) {
  double v = 0;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}

// protocol.hpp's table, read independently of the dispatcher.
bool WellFormed(const wire::Bytes& r) {
  if (r.empty()) return false;
  const std::size_t args = r.size() - 1;
  switch (r[0]) {
    case 1: {  // HELLO u32 version
      if (args != 4) return false;
      std::uint32_t version = 0;
      std::memcpy(&version, r.data() + 1, 4);
      return version == kProtocolVersion;
    }
    case 2: return args == 16 && std::isfinite(F64At(r, 1)) && std::isfinite(F64At(r, 9));
    case 3: return args == 9 && r[1] < 2 && std::isfinite(F64At(r, 2));
    case 7: case 8: return args == 1 && r[1] < 2;  // PAN, CAMERA: u8 camera
    case 4: case 5: case 6: case 9: case 10: return args == 0;
    default: return false;
  }
}

void DecodeResult(Op op, wire::Decoder& d) {
  switch (op) {
    case Op::kHello:
      OW_FUZZ_CHECK(d.U32() == kProtocolVersion, "HELLO answers another version");
      OW_FUZZ_CHECK(d.String(kMaxNameBytes) == "r4", "HELLO answers another robot");
      return;
    case Op::kSetCommand: case Op::kSetPan: return;
    case Op::kSonar: GetSonar(d); return;
    case Op::kCompass: case Op::kPan: d.F64(); return;
    case Op::kOdometry: GetOdometry(d); return;
    case Op::kCamera: GetCameraFrame(d); return;
    case Op::kLadar: GetLadar(d); return;
    case Op::kTruth: GetTruth(d); return;
  }
}

void CheckResponse(const wire::Bytes& request, const wire::Bytes& response) {
  const std::string req = fuzz::Printable(
      std::string_view(reinterpret_cast<const char*>(request.data()), request.size()), 40);
  try {
    wire::Decoder d(response);
    const ResponseHeader h = GetResponseHeader(d);
    const bool ok = WellFormed(request);
    OW_FUZZ_CHECK(h.status != Status::kFailed, "request " + req + ": " + d.String(kMaxReasonBytes));
    if (h.status == Status::kBadRequest) {
      const std::string reason = d.String(kMaxReasonBytes);
      d.ExpectEnd();
      OW_FUZZ_CHECK(!ok, "a well-formed request " + req + " is refused: " + reason);
      OW_FUZZ_CHECK(!reason.empty() && reason.find('\n') == std::string::npos, req);
      return;
    }
    OW_FUZZ_CHECK(ok, "a malformed request " + req + " is served");
    DecodeResult(*OpFromByte(request[0]), d);
    d.ExpectEnd();
  } catch (const wire::WireError& e) {
    fuzz::Fail("request " + req + ": the response does not decode: " + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // 64x48 cameras: the frame's size is not what is being tested.
  sim::World world(fuzz::Lab(), sim::SimOptions{}, fuzz::SmallCameraRobot(), 1);
  sim::SimulatedRobot r4(world, "r4");
  std::size_t at = 0;
  while (at < size) {
    std::size_t n = size - at;
    if (n >= 2) {
      n = std::min<std::size_t>(data[at] | (data[at + 1] << 8), size - at - 2);
      at += 2;
    }
    const wire::Bytes request(data + at, data + at + n);
    at += n;
    CheckResponse(request, Dispatch(r4, request));
    world.Step(0.05);
  }
  return 0;
}
