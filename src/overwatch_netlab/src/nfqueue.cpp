#include "nfqueue.hpp"

#include <arpa/inet.h>
#include <linux/netfilter.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

extern "C" {
#include <libnetfilter_queue/libnetfilter_queue.h>
#include <libnfnetlink/libnfnetlink.h>
}

namespace overwatch::netlab {

namespace {

std::string Errno(const std::string& what) { return what + ": " + std::strerror(errno); }

// Room for bursts of notifications (each ~100 bytes of metadata, ~1 KB of buffer accounting).
constexpr unsigned kReceiveBufferBytes = 8u << 20;

}  // namespace

NfQueue::NfQueue(std::uint16_t number, std::uint32_t maxlen, OnPacket on_packet)
    : number_(number), on_packet_(std::move(on_packet)) {
  handle_ = nfq_open();
  if (handle_ == nullptr) throw NfQueueError(Errno("nfq_open (needs CAP_NET_ADMIN)"));
  queue_ = nfq_create_queue(handle_, number, &NfQueue::Callback, this);
  if (queue_ == nullptr) {
    const std::string why = Errno("queue " + std::to_string(number) + ": bind");
    nfq_close(handle_);
    throw NfQueueError(why + " (not root, or bound by another process)");
  }
  if (nfq_set_mode(queue_, NFQNL_COPY_META, 0) < 0 || nfq_set_queue_maxlen(queue_, maxlen) < 0) {
    const std::string why = Errno("queue " + std::to_string(number) + ": configure");
    nfq_destroy_queue(queue_);
    nfq_close(handle_);
    throw NfQueueError(why);
  }
  nfnl_rcvbufsiz(nfq_nfnlh(handle_), kReceiveBufferBytes);
  fd_ = nfq_fd(handle_);
}

NfQueue::~NfQueue() {
  nfq_destroy_queue(queue_);  // the kernel drops what is still queued
  nfq_close(handle_);
}

int NfQueue::Callback(nfq_q_handle*, nfgenmsg*, nfq_data* nfa, void* self) {
  const nfqnl_msg_packet_hdr* header = nfq_get_msg_packet_hdr(nfa);
  if (header != nullptr) static_cast<NfQueue*>(self)->on_packet_(ntohl(header->packet_id));
  return 0;
}

int NfQueue::Drain() {
  alignas(8) char buffer[65536];
  int packets = 0;
  for (;;) {
    const ssize_t n = recv(fd_, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n > 0) {
      nfq_handle_packet(handle_, buffer, static_cast<int>(n));
      ++packets;
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == ENOBUFS) continue;  // lost notifications: counted by the kernel
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) throw NfQueueError(Errno("recv"));
    return packets;
  }
}

void NfQueue::Accept(std::uint32_t id) {
  if (nfq_set_verdict(queue_, id, NF_ACCEPT, 0, nullptr) < 0) {
    throw NfQueueError(Errno("verdict for packet " + std::to_string(id)));
  }
}

QueueKernelCounters NfQueue::KernelCounters() const {
  // queue_number peer_portid queue_total copy_mode copy_range queue_dropped user_dropped id_seq 1
  std::ifstream in("/proc/net/netfilter/nfnetlink_queue");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    long long number = -1, portid, total, mode, range, queue_dropped = -1, user_dropped = -1;
    if (f >> number >> portid >> total >> mode >> range >> queue_dropped >> user_dropped &&
        number == number_) {
      return {queue_dropped, user_dropped};
    }
  }
  return {};
}

}  // namespace overwatch::netlab
