#pragma once
// Orderly shutdown for DDS executables: SIGTERM and SIGINT are taken by one thread (sigwait),
// never asynchronously, so no DDS call ever runs inside a signal handler.
//
// Contract: construct it in main() before starting any other thread (threads inherit the
// blocked mask). flag() turns true on the first SIGTERM/SIGINT. The destructor wakes and joins
// the waiting thread whether or not a signal came.
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <thread>

namespace overwatch::dds {

class StopSignal {
 public:
  StopSignal() {
    sigemptyset(&signals_);
    sigaddset(&signals_, SIGTERM);
    sigaddset(&signals_, SIGINT);
    pthread_sigmask(SIG_BLOCK, &signals_, nullptr);
    waiter_ = std::thread([this] {
      int signal = 0;
      sigwait(&signals_, &signal);
      stop_ = true;
    });
  }
  ~StopSignal() {
    if (!stop_) pthread_kill(waiter_.native_handle(), SIGTERM);
    waiter_.join();
  }
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  const std::atomic<bool>& flag() const { return stop_; }

 private:
  sigset_t signals_;
  std::atomic<bool> stop_{false};
  std::thread waiter_;
};

}  // namespace overwatch::dds
