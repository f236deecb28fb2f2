#include "overwatch/util/periodic.hpp"

#include <cassert>
#include <cmath>

namespace overwatch::util {

Periodic::Periodic(double rate_hz)
    : period_ns_(static_cast<std::int64_t>(std::llround(1e9 / rate_hz))) {
  assert(rate_hz > 0 && rate_hz <= 1e6);
}

void Periodic::Done(std::int64_t now_ns) {
  while (next_ns_ <= now_ns) next_ns_ += period_ns_;
}

}  // namespace overwatch::util
