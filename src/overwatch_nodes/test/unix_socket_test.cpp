#include "overwatch/nodes/world/unix_socket.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "temp_dir.hpp"

namespace overwatch::nodes {
namespace {

using std::chrono::milliseconds;

// Accepts the one pending connection, waiting for it with a deadline.
UnixSocket AcceptWithin(UnixListener& listener, milliseconds deadline) {
  const auto until = std::chrono::steady_clock::now() + deadline;
  while (std::chrono::steady_clock::now() < until) {
    if (auto s = listener.Accept()) return std::move(*s);
    usleep(1000);  // polling an accept queue; the deadline bounds the wait
  }
  throw std::runtime_error("no connection within the deadline");
}

TEST(UnixSocket, FramesArriveWholeAndInOrder) {
  testing::TempDir dir;
  UnixListener listener(dir / "a.sock");
  UnixSocket client = UnixSocket::Connect(dir / "a.sock");
  UnixSocket server = AcceptWithin(listener, milliseconds(2000));
  const wire::Bytes big(640 * 480 * 3, 7);  // larger than the socket buffer
  std::thread sender([&] {
    client.SendFrame({1, 2, 3});
    client.SendFrame(big);
    client.SendFrame({});
  });
  EXPECT_EQ(server.ReceiveFrame(milliseconds(2000)), (wire::Bytes{1, 2, 3}));
  EXPECT_EQ(server.ReceiveFrame(milliseconds(2000)), big);
  EXPECT_EQ(server.ReceiveFrame(milliseconds(2000)), wire::Bytes{});
  sender.join();
}

TEST(UnixSocket, CleanCloseBetweenFramesIsNullopt) {
  testing::TempDir dir;
  UnixListener listener(dir / "a.sock");
  auto client = std::make_unique<UnixSocket>(UnixSocket::Connect(dir / "a.sock"));
  UnixSocket server = AcceptWithin(listener, milliseconds(2000));
  client.reset();
  EXPECT_EQ(server.ReceiveFrame(milliseconds(1000)), std::nullopt);
}

TEST(UnixSocket, SilenceTimesOut) {
  testing::TempDir dir;
  UnixListener listener(dir / "a.sock");
  UnixSocket client = UnixSocket::Connect(dir / "a.sock");
  UnixSocket server = AcceptWithin(listener, milliseconds(2000));
  EXPECT_THROW(server.ReceiveFrame(milliseconds(50)), SocketError);
}

TEST(UnixSocket, OversizedLengthIsRejected) {
  testing::TempDir dir;
  UnixListener listener(dir / "a.sock");
  UnixSocket client = UnixSocket::Connect(dir / "a.sock");
  UnixSocket server = AcceptWithin(listener, milliseconds(2000));
  const std::uint32_t huge = kMaxFrameBytes + 1;
  ASSERT_EQ(::send(client.fd(), &huge, sizeof huge, 0), static_cast<ssize_t>(sizeof huge));
  EXPECT_THROW(server.ReceiveFrame(milliseconds(1000)), SocketError);
}

TEST(UnixSocket, ConnectWithoutListenerThrows) {
  testing::TempDir dir;
  EXPECT_THROW(UnixSocket::Connect(dir / "nobody.sock"), SocketError);
}

TEST(UnixSocket, PathTooLongThrows) {
  EXPECT_THROW(UnixListener(std::string(200, 'x')), SocketError);
}

TEST(UnixListener, ReplacesAStaleSocketAndRemovesItsOwn) {
  testing::TempDir dir;
  const std::string path = dir / "a.sock";
  { UnixListener first(path); }
  EXPECT_FALSE(std::filesystem::exists(path));
  auto stale = std::make_unique<UnixListener>(path);
  UnixListener second(path);  // the first one's file is replaced, not an error
  EXPECT_NO_THROW(UnixSocket::Connect(path));
}

TEST(UnixListener, RefusesToReplaceARegularFile) {
  testing::TempDir dir;
  const std::string path = dir / "file";
  std::ofstream(path) << "x";
  EXPECT_THROW(UnixListener{path}, SocketError);
  EXPECT_TRUE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace overwatch::nodes
