#include "overwatch/core/vision/perception.hpp"

#include <utility>

#include "color_rules.hpp"
#include "perception_steps.hpp"
#include "row_kernels.hpp"

namespace overwatch::vision {

std::string_view SimdImplementation() { return to_string(detail::BestSimdLevel()); }

void PerceptionOptions::Validate() const {
  detail::ValidateNested(waypoint, "PerceptionOptions.waypoint");
  detail::ValidateNested(wall, "PerceptionOptions.wall");
  detail::ValidateNested(movement, "PerceptionOptions.movement");
}

struct FrameAnalyzer::Impl {
  explicit Impl(const PerceptionOptions& o)
      : options((o.Validate(), o)),
        // Red and blue as FindWayPoint sees them, yellow as FindNearestWall does.
        rules(detail::MakeColorRules(o.waypoint.color, o.wall.color)) {}

  PerceptionOptions options;
  detail::ColorRules rules;
  cv::Mat labels;  // CV_8UC1, reused from frame to frame
  detail::WayPointScratch waypoint;
  detail::WallCellStream wall;
  detail::MovementStream movement;
};

FrameAnalyzer::FrameAnalyzer(const PerceptionOptions& options)
    : impl_(std::make_unique<Impl>(options)) {}
FrameAnalyzer::~FrameAnalyzer() = default;
FrameAnalyzer::FrameAnalyzer(FrameAnalyzer&&) noexcept = default;
FrameAnalyzer& FrameAnalyzer::operator=(FrameAnalyzer&&) noexcept = default;

const PerceptionOptions& FrameAnalyzer::options() const { return impl_->options; }

FrameAnalysis FrameAnalyzer::Analyze(const cv::Mat& current, const cv::Mat& previous) {
  detail::RequireRgbImage(current, "FrameAnalyzer::Analyze: current");
  Impl& s = *impl_;
  s.waypoint.checker.Begin(current.size(), s.options.waypoint);
  s.wall.Begin(current.size(), s.options.wall);
  const bool movement =
      !previous.empty() && previous.type() == CV_8UC3 && previous.size() == current.size();
  if (movement) s.movement.Begin(current.size(), s.options.movement);
  // One sweep: row y is classified and compared with the previous frame while it is in L1,
  // so the current frame is read from memory once.
  detail::ClassifyFrame(current, s.rules, s.labels, &s.waypoint.checker, &s.wall,
                        movement ? &previous : nullptr, &s.movement);
  s.waypoint.checker.End();
  FrameAnalysis out;
  out.waypoint = detail::EstimateWayPoint(s.labels, s.options.waypoint, s.waypoint);
  out.wall_cells = s.wall.End(s.options.wall);
  if (movement) out.movement = s.movement.End(s.options.movement);
  return out;
}

namespace detail {

void ClassifyFrame(const cv::Mat& rgb, const ColorRules& rules, cv::Mat& labels,
                   CheckerCellStream* checker, WallCellStream* wall, const cv::Mat* previous,
                   MovementStream* movement) {
  labels.create(rgb.size(), CV_8UC1);
  for (int y = 0; y < rgb.rows; ++y) {
    const LabelSinks sinks{wall != nullptr ? wall->SinkForRow(y) : nullptr,
                           checker != nullptr ? checker->SinkForRow(y) : nullptr};
    LabelRow(rgb.ptr<std::uint8_t>(y), labels.ptr<std::uint8_t>(y), rgb.cols, rules, sinks);
    if (previous != nullptr) {
      movement->AddRow(previous->ptr<std::uint8_t>(y), rgb.ptr<std::uint8_t>(y), y);
    }
  }
}

}  // namespace detail
}  // namespace overwatch::vision
