#include "overwatch/core/vision/perception.hpp"

#include <utility>

#include "color_rules.hpp"
#include "perception_steps.hpp"

namespace overwatch::vision {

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
  detail::WallScratch wall;
  detail::MovementScratch movement;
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
  detail::LabelImage(current, s.rules, s.labels);
  FrameAnalysis out;
  out.waypoint = detail::EstimateWayPoint(s.labels, s.options.waypoint, s.waypoint);
  out.wall_cells = detail::CountWallCellsInLabels(s.labels, s.options.wall, s.wall);
  if (!previous.empty() && previous.type() == CV_8UC3 && previous.size() == current.size()) {
    out.movement = detail::EstimateMovement(previous, current, s.options.movement, s.movement);
  }
  return out;
}

}  // namespace overwatch::vision
