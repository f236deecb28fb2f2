#include "overwatch/nodes/world/protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace overwatch::nodes::world {
namespace {

TEST(Protocol, OdometryAndTruthRoundTrip) {
  Odometry2D odo;
  odo.pose = {1.25, -3.5, 0.75};
  odo.velocity = {0.4, -0.2};
  Truth truth{{2.0, 3.0, -1.0}, {0.5, 0.1}, 12.5, 3};
  wire::Encoder e;
  Put(e, odo);
  Put(e, truth);
  const wire::Bytes bytes = e.Take();
  wire::Decoder d(bytes);
  const Odometry2D o = GetOdometry(d);
  const Truth t = GetTruth(d);
  EXPECT_EQ(o.pose.x_m, 1.25);
  EXPECT_EQ(o.pose.yaw_rad, 0.75);
  EXPECT_EQ(o.velocity.angular_radps, -0.2);
  EXPECT_EQ(t.pose.y_m, 3.0);
  EXPECT_EQ(t.distance_m, 12.5);
  EXPECT_EQ(t.collisions, 3);
  d.ExpectEnd();
}

TEST(Protocol, SonarRingKeepsNoEchoAsInfinity) {
  robot::SonarRing ring{};
  for (int i = 0; i < robot::kNumSonars; ++i) ring[i] = 0.5 + i;
  ring[3] = std::numeric_limits<double>::infinity();
  wire::Encoder e;
  Put(e, ring);
  const wire::Bytes bytes = e.Take();
  wire::Decoder d(bytes);
  const robot::SonarRing back = GetSonar(d);
  EXPECT_TRUE(std::isinf(back[3]));
  EXPECT_EQ(back[16], 16.5);
}

TEST(Protocol, CameraFrameRoundTripsPixelsExactly) {
  robot::CameraFrame f;
  f.rgb.create(24, 32, CV_8UC3);
  cv::RNG rng(42);
  rng.fill(f.rgb, cv::RNG::UNIFORM, 0, 256);
  f.stamp_ns = 123456789;
  f.pan_rad = -0.3;
  wire::Encoder e;
  Put(e, f);
  const wire::Bytes bytes = e.Take();
  wire::Decoder d(bytes);
  const robot::CameraFrame back = GetCameraFrame(d);
  EXPECT_EQ(back.stamp_ns, f.stamp_ns);
  EXPECT_EQ(back.pan_rad, f.pan_rad);
  ASSERT_EQ(back.rgb.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(back.rgb, f.rgb, cv::NORM_INF), 0.0);
}

TEST(Protocol, CameraFrameFromARoiIsPackedFirst) {
  cv::Mat big(40, 40, CV_8UC3, cv::Scalar(1, 2, 3));
  big(cv::Rect(5, 5, 10, 10)).setTo(cv::Scalar(9, 8, 7));
  robot::CameraFrame f;
  f.rgb = big(cv::Rect(5, 5, 10, 10));
  wire::Encoder e;
  Put(e, f);
  const wire::Bytes bytes = e.Take();
  wire::Decoder d(bytes);
  const cv::Mat back = GetCameraFrame(d).rgb;
  EXPECT_EQ(back.at<cv::Vec3b>(9, 9), cv::Vec3b(9, 8, 7));
}

TEST(Protocol, CameraFrameWithLyingSizeThrows) {
  robot::CameraFrame f;
  f.rgb = cv::Mat(4, 4, CV_8UC3, cv::Scalar(0, 0, 0));
  wire::Encoder e;
  Put(e, f);
  wire::Bytes bytes = e.Take();
  bytes[16] = 5;  // rows field (after i64 stamp, f64 pan): 5 rows, pixels for 4
  wire::Decoder d(bytes);
  EXPECT_THROW(GetCameraFrame(d), wire::WireError);
}

TEST(Protocol, LadarRoundTrips) {
  robot::LadarScan s;
  s.angle_min_rad = -1.5;
  s.angle_increment_rad = 0.01;
  s.range_max_m = 8;
  s.ranges_m = {1.0f, 2.5f, std::numeric_limits<float>::infinity()};
  wire::Encoder e;
  Put(e, s);
  const wire::Bytes bytes = e.Take();
  wire::Decoder d(bytes);
  const robot::LadarScan back = GetLadar(d);
  EXPECT_EQ(back.angle_min_rad, -1.5);
  ASSERT_EQ(back.ranges_m.size(), 3u);
  EXPECT_EQ(back.ranges_m[1], 2.5f);
  EXPECT_TRUE(std::isinf(back.ranges_m[2]));
}

TEST(Protocol, CameraIndexOutOfRangeThrows) {
  const wire::Bytes bytes{2};
  wire::Decoder d(bytes);
  EXPECT_THROW(GetCamera(d), wire::WireError);
}

TEST(Protocol, OpNumbersAreStable) {
  EXPECT_EQ(static_cast<int>(Op::kHello), 1);
  EXPECT_EQ(static_cast<int>(Op::kTruth), 10);
  EXPECT_EQ(OpFromByte(0), std::nullopt);
  EXPECT_EQ(OpFromByte(11), std::nullopt);
  EXPECT_EQ(OpFromByte(8), Op::kCamera);
  EXPECT_EQ(to_string(Op::kCamera), "CAMERA");
}

TEST(Protocol, ErrorResponseCarriesStatusTimeAndReason) {
  const wire::Bytes bytes = ErrorResponse(Status::kBadRequest, 42, "nope");
  wire::Decoder d(bytes);
  const ResponseHeader h = GetResponseHeader(d);
  EXPECT_EQ(h.status, Status::kBadRequest);
  EXPECT_EQ(h.sim_time_ns, 42);
  EXPECT_EQ(d.String(kMaxReasonBytes), "nope");
}

// Property checks on mutated frames (seeded): every decoder, given a frame made from a valid
// encoding by flipping, cutting, extending or overwriting bytes, either takes the whole frame
// and its value encodes back to exactly those bytes, or refuses it with a wire::WireError whose
// message is one non-empty line. Any other exception, or a decode that drops or invents bytes,
// fails. (The fuzz targets world_request and world_response check the same at scale.)
template <class Get>
void CheckDecoderOnMutations(const char* name, const wire::Bytes& valid, Get get,
                             std::mt19937& rng, int& accepted, int& refused) {
  for (int i = 0; i < 400; ++i) {
    wire::Bytes frame = valid;
    switch (rng() % 5) {
      case 0: if (!frame.empty()) frame[rng() % frame.size()] ^= 1u << (rng() % 8); break;
      case 1: frame.resize(rng() % (frame.size() + 1)); break;
      case 2: frame.push_back(static_cast<std::uint8_t>(rng())); break;
      case 3:  // a length or size field somewhere made large
        if (frame.size() >= 4) {
          const std::size_t at = rng() % (frame.size() - 3);
          for (std::size_t j = 0; j < 4; ++j) frame[at + j] = 0xff;
        }
        break;
      default: for (auto& b : frame) if (rng() % 8 == 0) b = static_cast<std::uint8_t>(rng());
    }
    wire::Encoder again;
    try {
      wire::Decoder d(frame);
      const auto value = get(d);
      d.ExpectEnd();
      Put(again, value);
    } catch (const wire::WireError& e) {
      const std::string what = e.what();
      EXPECT_FALSE(what.empty()) << name;
      EXPECT_EQ(what.find('\n'), std::string::npos) << name << ": " << what;
      ++refused;
      continue;
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": not a WireError: " << e.what();
      continue;
    }
    EXPECT_EQ(again.Take(), frame) << name << ": the decoded value encodes to other bytes";
    ++accepted;
  }
}

TEST(Protocol, MutatedFramesDecodeAndEncodeBackOrAreRefusedWithAWireError) {
  std::mt19937 rng(7);
  const auto encoded = [](const auto& value) {
    wire::Encoder e;
    Put(e, value);
    return e.Take();
  };
  robot::SonarRing ring{};
  for (int i = 0; i < robot::kNumSonars; ++i) ring[i] = 0.5 + i;
  ring[2] = std::numeric_limits<double>::infinity();
  robot::CameraFrame frame;
  frame.rgb = cv::Mat(3, 4, CV_8UC3, cv::Scalar(10, 20, 30));
  frame.stamp_ns = 123;
  frame.pan_rad = 0.5;
  robot::LadarScan scan{-1.5, 0.01, 8.0, {1.0f, 2.5f, std::numeric_limits<float>::infinity()}};
  const Truth truth{{2.0, 3.0, -1.0}, {0.5, 0.1}, 12.5, 3};
  const Odometry2D odometry{{1.25, -3.5, 0.75}, {0.4, -0.2}};
  int accepted = 0;
  int refused = 0;
  CheckDecoderOnMutations("Pose2D", encoded(odometry.pose), GetPose, rng, accepted, refused);
  CheckDecoderOnMutations("Twist2D", encoded(odometry.velocity), GetTwist, rng, accepted, refused);
  CheckDecoderOnMutations("Odometry2D", encoded(odometry), GetOdometry, rng, accepted, refused);
  CheckDecoderOnMutations("SonarRing", encoded(ring), GetSonar, rng, accepted, refused);
  CheckDecoderOnMutations("CameraFrame", encoded(frame), GetCameraFrame, rng, accepted, refused);
  CheckDecoderOnMutations("LadarScan", encoded(scan), GetLadar, rng, accepted, refused);
  CheckDecoderOnMutations("Truth", encoded(truth), GetTruth, rng, accepted, refused);
  // Both outcomes were exercised (a generator that only made garbage would test one side).
  EXPECT_GT(accepted, 500);
  EXPECT_GT(refused, 500);
}

}  // namespace
}  // namespace overwatch::nodes::world
