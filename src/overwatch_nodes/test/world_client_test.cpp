// WorldClient and WorldRobot against a scripted fake world (no simulator needed).
#include "overwatch/nodes/world/world_client.hpp"

#include <gtest/gtest.h>
#include <poll.h>

#include <functional>
#include <thread>

#include "overwatch/nodes/backend/backend_factory.hpp"
#include "overwatch/nodes/backend/world_robot.hpp"
#include "temp_dir.hpp"

namespace overwatch::nodes::world {
namespace {

using std::chrono::milliseconds;
using Handler = std::function<std::optional<wire::Bytes>(const wire::Bytes& request)>;

wire::Bytes HelloReply(std::uint32_t version, const std::string& robot) {
  wire::Encoder e = BeginResponse(Status::kOk, 0);
  e.U32(version);
  e.String(robot);
  return e.Take();
}

// Serves one connection on its own thread: each request goes to the handler; a nullopt reply
// hangs up. Joins on destruction.
class FakeWorld {
 public:
  FakeWorld(const std::string& path, Handler handler)
      : listener_(path), thread_([this, handler] { Run(handler); }) {}
  ~FakeWorld() { thread_.join(); }

 private:
  void Run(const Handler& handler) {
    pollfd p{listener_.fd(), POLLIN, 0};
    if (::poll(&p, 1, 5000) <= 0) return;
    std::optional<UnixSocket> s = listener_.Accept();
    if (!s) return;
    try {
      while (std::optional<wire::Bytes> request = s->ReceiveFrame(milliseconds(5000))) {
        std::optional<wire::Bytes> reply = handler(*request);
        if (!reply) return;
        s->SendFrame(*reply);
      }
    } catch (const SocketError&) {
    }
  }
  UnixListener listener_;
  std::thread thread_;
};

// Answers hello as `robot`, then a fixed compass reading at t = 7 ns, everything else refused.
Handler Scripted(const std::string& robot) {
  return [robot](const wire::Bytes& req) -> std::optional<wire::Bytes> {
    switch (static_cast<Op>(req.at(0))) {
      case Op::kHello: return HelloReply(kProtocolVersion, robot);
      case Op::kCompass: {
        wire::Encoder e = BeginResponse(Status::kOk, 7);
        e.F64(1.25);
        return e.Take();
      }
      case Op::kSonar: return std::nullopt;  // the world "crashes"
      default: return ErrorResponse(Status::kBadRequest, 7, "scripted refusal");
    }
  };
}

TEST(WorldClient, HandshakeLearnsTheRobotAndCallsCarrySimTime) {
  testing::TempDir dir;
  FakeWorld world(dir / "r4.sock", Scripted("r4"));
  WorldClient client(dir / "r4.sock");
  EXPECT_EQ(client.robot(), "r4");
  const robot::Stamped<double> yaw = client.Compass();
  EXPECT_EQ(yaw.value, 1.25);
  EXPECT_EQ(yaw.stamp_ns, 7);
}

TEST(WorldClient, RefusalBecomesBackendErrorWithTheReason) {
  testing::TempDir dir;
  FakeWorld world(dir / "r4.sock", Scripted("r4"));
  WorldClient client(dir / "r4.sock");
  try {
    client.Odometry();
    FAIL() << "refusal not reported";
  } catch (const robot::RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("scripted refusal"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ODOMETRY"), std::string::npos) << e.what();
  }
}

TEST(WorldClient, LostWorldBecomesBackendError) {
  testing::TempDir dir;
  FakeWorld world(dir / "r4.sock", Scripted("r4"));
  WorldClient client(dir / "r4.sock");
  EXPECT_THROW(client.Sonar(), robot::RobotError);
}

TEST(WorldClient, OtherProtocolVersionIsRejected) {
  testing::TempDir dir;
  FakeWorld world(dir / "r4.sock", [](const wire::Bytes&) -> std::optional<wire::Bytes> {
    return HelloReply(kProtocolVersion + 1, "r4");
  });
  EXPECT_THROW(WorldClient(dir / "r4.sock"), robot::RobotError);
}

TEST(WorldClient, ResponseWithTrailingBytesIsMalformed) {
  testing::TempDir dir;
  FakeWorld world(dir / "r4.sock", [](const wire::Bytes& req) -> std::optional<wire::Bytes> {
    if (static_cast<Op>(req.at(0)) == Op::kHello) return HelloReply(kProtocolVersion, "r4");
    wire::Encoder e = BeginResponse(Status::kOk, 0);
    e.F64(1.0);
    e.U8(0);  // one byte too many for a compass reading
    return e.Take();
  });
  WorldClient client(dir / "r4.sock");
  EXPECT_THROW(client.Compass(), robot::RobotError);
}

TEST(WorldClient, NoWorldIsBackendError) {
  testing::TempDir dir;
  EXPECT_THROW(WorldClient(dir / "none.sock"), robot::RobotError);
}

TEST(WorldRobot, RefusesASocketServingAnotherRobot) {
  testing::TempDir dir;
  FakeWorld world(dir / "r4.sock", Scripted("r5"));
  EXPECT_THROW(WorldRobot("r4", dir / "r4.sock"), robot::RobotError);
}

TEST(BackendFactory, ParsesKnownNamesAndRejectsOthers) {
  EXPECT_EQ(ParseBackendKind("sim"), BackendKind::kSim);
  try {
    ParseBackendKind("atrv");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("atrv"), std::string::npos);
  }
  BackendOptions options;
  options.robot = "r4";
  EXPECT_THROW(options.Validate(), std::invalid_argument);  // sim needs a socket
}

}  // namespace
}  // namespace overwatch::nodes::world
