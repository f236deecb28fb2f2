#include "peer_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace overwatch::dds::test {

namespace {

using Clock = std::chrono::steady_clock;

std::set<std::string> MappedShmFiles(const std::string& maps_path) {
  std::set<std::string> files;
  std::ifstream maps(maps_path);
  std::string line;
  while (std::getline(maps, line)) {
    const auto at = line.find("/dev/shm/");
    if (at == std::string::npos) continue;
    std::string path = line.substr(at);
    if (const auto del = path.find(" (deleted)"); del != std::string::npos) path.resize(del);
    files.insert(path);
  }
  return files;
}

std::vector<std::string> Environment(const std::map<std::string, std::string>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const std::string key = entry.substr(0, entry.find('='));
    if (extra.count(key) == 0) env.push_back(entry);
  }
  for (const auto& [key, value] : extra) env.push_back(key + "=" + value);
  return env;
}

std::vector<char*> Pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

}  // namespace

PeerProcess::PeerProcess(const std::vector<std::string>& args,
                         const std::map<std::string, std::string>& env) {
  int out_pipe[2];
  int err_pipe[2];
  if (pipe2(out_pipe, O_CLOEXEC) != 0 || pipe2(err_pipe, O_CLOEXEC) != 0) {
    throw std::runtime_error("pipe failed");
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  std::vector<std::string> argv{OVERWATCH_DDS_PEER};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<std::string> envp = Environment(env);
  const int rc = posix_spawn(&pid_, argv[0].c_str(), &actions, nullptr, Pointers(argv).data(),
                             Pointers(envp).data());
  posix_spawn_file_actions_destroy(&actions);
  close(out_pipe[1]);
  close(err_pipe[1]);
  stdout_fd_ = out_pipe[0];
  stderr_fd_ = err_pipe[0];
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
}

PeerProcess::~PeerProcess() {
  if (!result_) Stop(std::chrono::seconds(5));
  for (const auto& file : LeftoverFiles()) std::filesystem::remove(file);
  close(stdout_fd_);
  close(stderr_fd_);
}

std::optional<std::string> PeerProcess::ReadLine(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      return line;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return std::nullopt;
    pollfd pfd{stdout_fd_, POLLIN, 0};
    if (poll(&pfd, 1, static_cast<int>(left.count())) <= 0) return std::nullopt;
    char chunk[512];
    const ssize_t n = read(stdout_fd_, chunk, sizeof(chunk));
    if (n <= 0) return std::nullopt;
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

bool PeerProcess::WaitForLine(const std::string& prefix, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    const auto line = ReadLine(left);
    if (!line) return false;
    if (line->rfind(prefix, 0) == 0) return true;
  }
  return false;
}

std::set<std::string> PeerProcess::SharedMemoryFiles() {
  const auto files = MappedShmFiles("/proc/" + std::to_string(pid_) + "/maps");
  shm_files_.insert(files.begin(), files.end());
  return files;
}

PeerResult PeerProcess::Stop(std::chrono::milliseconds timeout) {
  if (result_) return *result_;
  kill(pid_, SIGTERM);
  return Reap(timeout);
}

PeerResult PeerProcess::Wait(std::chrono::milliseconds timeout) {
  if (result_) return *result_;
  return Reap(timeout);
}

PeerResult PeerProcess::Reap(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  int status = 0;
  pid_t done = 0;
  while ((done = waitpid(pid_, &status, WNOHANG)) == 0 && Clock::now() < deadline) {
    // The child's exit is not observable as a condition we could block on with a deadline
    // without SIGCHLD plumbing; poll its stderr pipe (which closes at exit) instead.
    pollfd pfd{stderr_fd_, POLLHUP, 0};
    poll(&pfd, 1, 20);
  }
  if (done == 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, &status, 0);
  }
  PeerResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.stderr_text = DrainStderr();
  result_ = result;
  return result;
}

std::string PeerProcess::DrainStderr() {
  std::string text;
  char chunk[512];
  fcntl(stderr_fd_, F_SETFL, O_NONBLOCK);
  ssize_t n = 0;
  while ((n = read(stderr_fd_, chunk, sizeof(chunk))) > 0) text.append(chunk, static_cast<std::size_t>(n));
  return text;
}

std::set<std::string> PeerProcess::LeftoverFiles() const {
  std::set<std::string> left;
  for (const auto& file : shm_files_) {
    if (std::filesystem::exists(file)) left.insert(file);
  }
  return left;
}

PeerResult RunPeer(const std::vector<std::string>& args,
                   const std::map<std::string, std::string>& env) {
  PeerProcess peer(args, env);
  return peer.Wait(std::chrono::seconds(30));
}

std::set<std::string> OwnSharedMemoryFiles() { return MappedShmFiles("/proc/self/maps"); }

}  // namespace overwatch::dds::test
