#pragma once
// Cyclone's log sink is process-wide. overwatch_dds routes it to spdlog, one line per entry
// ("cyclonedds: message"). While a LogCapture is alive entries are recorded instead, so that a
// rejected config becomes one ConfigError line naming the file, the element and the value.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace overwatch::dds::cyclone {

struct CapturedLog {
  std::mutex mutex;
  std::vector<std::string> errors;  // error and warning entries, header stripped, in order
};

class LogCapture {
 public:
  LogCapture();   // starts recording
  ~LogCapture();  // stops recording; the log goes to spdlog again
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;

  std::vector<std::string> Errors() const;

 private:
  std::unique_ptr<CapturedLog> captured_;
};

// Installs the spdlog forwarder (idempotent).
void RouteLogToSpdlog();

}  // namespace overwatch::dds::cyclone
