#include "cyclone_log.hpp"

#include <string_view>

#include <dds/dds.h>
#include <dds/ddsrt/log.h>
#include <spdlog/spdlog.h>

namespace overwatch::dds::cyclone {

namespace {

// The message without Cyclone's "<time> [<domain>] <thread>: " header and trailing newline.
std::string_view Text(const dds_log_data_t* data) {
  std::string_view text(data->message, data->size);
  if (data->hdrsize <= text.size()) text.remove_prefix(data->hdrsize);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
  return text;
}

void Forward(void*, const dds_log_data_t* data) {
  const std::string_view text = Text(data);
  if (data->priority & (DDS_LC_FATAL | DDS_LC_ERROR)) {
    spdlog::error("cyclonedds: {}", text);
  } else if (data->priority & DDS_LC_WARNING) {
    spdlog::warn("cyclonedds: {}", text);
  } else {
    spdlog::debug("cyclonedds: {}", text);
  }
}

void Record(void* arg, const dds_log_data_t* data) {
  auto* captured = static_cast<CapturedLog*>(arg);
  if (!(data->priority & (DDS_LC_FATAL | DDS_LC_ERROR | DDS_LC_WARNING))) return;
  std::lock_guard<std::mutex> lock(captured->mutex);
  captured->errors.emplace_back(Text(data));
}

}  // namespace

LogCapture::LogCapture() : captured_(std::make_unique<CapturedLog>()) {
  dds_set_log_sink(&Record, captured_.get());
}

LogCapture::~LogCapture() { RouteLogToSpdlog(); }

std::vector<std::string> LogCapture::Errors() const {
  std::lock_guard<std::mutex> lock(captured_->mutex);
  return captured_->errors;
}

void RouteLogToSpdlog() { dds_set_log_sink(&Forward, nullptr); }

}  // namespace overwatch::dds::cyclone
