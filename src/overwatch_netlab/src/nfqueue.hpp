#pragma once
// One netfilter queue (NFQUEUE target), bound by this process in its network namespace, over
// libnetfilter_queue. Metadata only (no payload copied): the delayer needs each packet's id.
//
// Contract: packets that iptables sends to the queue wait in the kernel until Accept(id); while
// no process has the queue bound they are dropped (the rules carry no
// --queue-bypass: a dead delayer fails closed, docs/network.md). Not thread-safe.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

struct nfq_handle;
struct nfq_q_handle;
struct nfq_data;
struct nfgenmsg;

namespace overwatch::netlab {

class NfQueueError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The kernel's counters of one queue (/proc/net/netfilter/nfnetlink_queue).
struct QueueKernelCounters {
  std::int64_t queue_dropped = -1;  // queue full (maxlen)
  std::int64_t user_dropped = -1;   // could not be handed to this process (socket buffer full)
};

class NfQueue {
 public:
  using OnPacket = std::function<void(std::uint32_t id)>;

  // Binds queue `number` with room for `maxlen` packets; throws NfQueueError (not root, queue
  // already bound by another process, ...).
  NfQueue(std::uint16_t number, std::uint32_t maxlen, OnPacket on_packet);
  ~NfQueue();
  NfQueue(const NfQueue&) = delete;
  NfQueue& operator=(const NfQueue&) = delete;

  int fd() const { return fd_; }
  // Reads every packet notification waiting on fd() and calls on_packet for each; returns how
  // many. Notifications the kernel could not deliver are counted in user_dropped.
  int Drain();
  void Accept(std::uint32_t id);
  QueueKernelCounters KernelCounters() const;

 private:
  static int Callback(nfq_q_handle* qh, nfgenmsg* msg, nfq_data* nfa, void* self);

  std::uint16_t number_;
  OnPacket on_packet_;
  nfq_handle* handle_ = nullptr;
  nfq_q_handle* queue_ = nullptr;
  int fd_ = -1;
};

}  // namespace overwatch::netlab
