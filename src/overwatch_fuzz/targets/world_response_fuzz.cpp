// The world IPC response decoders (protocol.hpp) as WorldClient reads a response: the header,
// then for a non-OK status the reason, for kOk the op's result, then the end of the frame.
// Input: 1 byte op (the request the response answers, mod 10 + 1), then the response frame.
// The contract: wire::WireError with a one-line message, or a decoded response that encodes
// back to exactly the frame's bytes (the field codecs are exact inverses: no byte of the frame
// is ignored, none is invented).
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "overwatch/nodes/world/protocol.hpp"

namespace {

using namespace overwatch;
using namespace overwatch::nodes::world;
namespace wire = overwatch::nodes::wire;

// Decodes the op's result from d and appends its encoding to e.
void Reencode(Op op, wire::Decoder& d, wire::Encoder& e) {
  switch (op) {
    case Op::kHello:
      e.U32(d.U32());
      e.String(d.String(kMaxNameBytes));
      return;
    case Op::kSetCommand: case Op::kSetPan: return;
    case Op::kSonar: Put(e, GetSonar(d)); return;
    case Op::kCompass: case Op::kPan: e.F64(d.F64()); return;
    case Op::kOdometry: Put(e, GetOdometry(d)); return;
    case Op::kCamera: Put(e, GetCameraFrame(d)); return;
    case Op::kLadar: Put(e, GetLadar(d)); return;
    case Op::kTruth: Put(e, GetTruth(d)); return;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return -1;
  const Op op = *OpFromByte(static_cast<std::uint8_t>(data[0] % 10 + 1));
  const wire::Bytes frame(data + 1, data + size);
  wire::Encoder e;
  try {
    wire::Decoder d(frame);
    const ResponseHeader h = GetResponseHeader(d);
    e = BeginResponse(h.status, h.sim_time_ns);
    if (h.status != Status::kOk) {
      e.String(d.String(kMaxReasonBytes));
    } else {
      Reencode(op, d, e);
    }
    d.ExpectEnd();
  } catch (const wire::WireError& err) {
    fuzz::ExpectOneLine(err, "WireError");
    return 0;
  }
  OW_FUZZ_CHECK(e.Take() == frame, std::string(to_string(op)) + ": the response re-encodes "
                                   "to other bytes");
  return 0;
}
