#pragma once
// A child process running overwatch_dds_peer, started and stopped by PID. RAII: the destructor
// stops it (SIGTERM, then SIGKILL after a grace period), reaps it, and removes any of the
// shared-memory files it had mapped that it left behind (a hard kill leaves Fast DDS's).
#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace overwatch::dds::test {

struct PeerResult {
  int exit_code = -1;  // -1: killed by a signal
  std::string stderr_text;
};

class PeerProcess {
 public:
  // Starts OVERWATCH_DDS_PEER with args and the environment additions env (e.g.
  // {"OVERWATCH_DDS", "cyclonedds"}). Throws std::runtime_error when it cannot be started.
  PeerProcess(const std::vector<std::string>& args, const std::map<std::string, std::string>& env);
  ~PeerProcess();
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;

  pid_t pid() const { return pid_; }

  // The next stdout line, or nullopt at end of output or when timeout passes.
  std::optional<std::string> ReadLine(std::chrono::milliseconds timeout);
  // Reads lines until one starts with prefix; false on timeout or end of output.
  bool WaitForLine(const std::string& prefix, std::chrono::milliseconds timeout);

  // /dev/shm files the process has mapped now (from /proc/<pid>/maps); remembered for cleanup.
  std::set<std::string> SharedMemoryFiles();

  // Sends SIGTERM and reaps the process, waiting up to timeout (then SIGKILL).
  PeerResult Stop(std::chrono::milliseconds timeout);
  // Reaps the process once it exits on its own, waiting up to timeout (then SIGKILL).
  PeerResult Wait(std::chrono::milliseconds timeout);

  // Files from SharedMemoryFiles() that still exist.
  std::set<std::string> LeftoverFiles() const;

 private:
  PeerResult Reap(std::chrono::milliseconds timeout);
  std::string DrainStderr();

  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  int stderr_fd_ = -1;
  std::string buffer_;
  std::set<std::string> shm_files_;
  std::optional<PeerResult> result_;
};

// Runs the peer to completion (timeout 30 s) and returns its exit code and stderr.
PeerResult RunPeer(const std::vector<std::string>& args,
                   const std::map<std::string, std::string>& env);

// /dev/shm files mapped by this process.
std::set<std::string> OwnSharedMemoryFiles();

}  // namespace overwatch::dds::test
