#include "fastdds_log.hpp"

#include <utility>

#include <fastdds/dds/log/Log.hpp>
#include <spdlog/spdlog.h>

namespace overwatch::dds::fastdds {

namespace {

using eprosima::fastdds::dds::Log;

// Forwards to spdlog, or records into `captured` when set.
class Consumer : public eprosima::fastdds::dds::LogConsumer {
 public:
  explicit Consumer(std::shared_ptr<CapturedLog> captured) : captured_(std::move(captured)) {}

  void Consume(const Log::Entry& entry) override {
    const char* category = entry.context.category ? entry.context.category : "?";
    if (captured_ && entry.kind != Log::Kind::Info) {
      std::lock_guard<std::mutex> lock(captured_->mutex);
      captured_->errors.push_back(entry.message);
      return;
    }
    switch (entry.kind) {
      case Log::Kind::Error: spdlog::error("fastdds [{}] {}", category, entry.message); break;
      case Log::Kind::Warning: spdlog::warn("fastdds [{}] {}", category, entry.message); break;
      case Log::Kind::Info: spdlog::debug("fastdds [{}] {}", category, entry.message); break;
    }
  }

 private:
  std::shared_ptr<CapturedLog> captured_;
};

void Install(std::shared_ptr<CapturedLog> captured) {
  Log::Flush();
  Log::ClearConsumers();
  Log::RegisterConsumer(std::make_unique<Consumer>(std::move(captured)));
}

}  // namespace

LogCapture::LogCapture() : captured_(std::make_shared<CapturedLog>()) { Install(captured_); }

LogCapture::~LogCapture() { Install(nullptr); }

std::vector<std::string> LogCapture::Errors() {
  Log::Flush();
  std::lock_guard<std::mutex> lock(captured_->mutex);
  return captured_->errors;
}

void RouteLogToSpdlog() { Install(nullptr); }

}  // namespace overwatch::dds::fastdds
