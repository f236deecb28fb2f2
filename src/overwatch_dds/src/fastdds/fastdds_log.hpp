#pragma once
// Fast DDS's log is process-wide. overwatch_dds routes it to spdlog, one line per entry
// ("fastdds [CATEGORY] message"), instead of Fast DDS's multi-line coloured console output.
// While a LogCapture is alive its entries are recorded instead, so that a rejected config
// file becomes one ConfigError line naming the file and the offending element.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace overwatch::dds::fastdds {

struct CapturedLog {
  std::mutex mutex;
  std::vector<std::string> errors;  // Error and Warning entries, in order
};

class LogCapture {
 public:
  LogCapture();   // starts recording
  ~LogCapture();  // stops recording; the log goes to spdlog again
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;

  // Every entry logged so far (flushes Fast DDS's log thread first).
  std::vector<std::string> Errors();

 private:
  std::shared_ptr<CapturedLog> captured_;
};

// Installs the spdlog forwarder (idempotent).
void RouteLogToSpdlog();

}  // namespace overwatch::dds::fastdds
