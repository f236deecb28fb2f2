// Every conversion from the DDS wire to the core, on both vendors (dds_codec.hpp,
// dds_core_checks.hpp). Input: 1 byte choosing the topic type (its index in
// msgs::TopicTypes, mod their number), then a serialized payload as a DataReader receives it
// (encapsulation header, XCDR1 body): images with lying sizes, NaN ranges, sequences longer than
// the payload or than their IDL bound, strings without their NUL, bools that are 7.
// The contract, for each vendor that accepts the payload:
//   - the sample converts to the core as conversions.hpp promises (dds_core_checks.hpp);
//   - it can be sent on: the generated ToWire takes it (no string or sequence over its IDL
//     bound was let in), and what that vendor then writes, both vendors read back to a sample
//     that writes the very same bytes again (what one vendor received, the other receives
//     unchanged; NaNs compared bit for bit).
// A refusal is a clean false from the vendor; any throw, sanitizer report or property failure
// is a finding.
#include <cstdint>
#include <string>
#include <tuple>
#include <utility>

#include "dds_codec.hpp"
#include "dds_core_checks.hpp"
#include "fuzz_check.hpp"
#include "overwatch/dds/errors.hpp"

namespace {

using namespace overwatch;
using Topics = msgs::TopicTypes<std::tuple>;

template <class T>
struct Vendor {
  const char* name;
  bool (*decode)(const std::uint8_t*, std::size_t, T&);
  fuzz::Payload (*encode)(const T&);
};

template <class T>
void Check(const std::uint8_t* data, std::size_t size) {
  const Vendor<T> vendors[] = {{"Fast DDS", &fuzz::fastdds::Decode<T>, &fuzz::fastdds::Encode<T>},
                               {"Cyclone", &fuzz::cyclone::Decode<T>, &fuzz::cyclone::Encode<T>}};
  for (const Vendor<T>& v : vendors) {
    T sample;
    if (!v.decode(data, size, sample)) continue;
    fuzz::CheckToCore(sample);
    fuzz::Payload sent;
    try {
      sent = v.encode(sample);
    } catch (const dds::InvalidSampleError& e) {
      fuzz::Fail(std::string(v.name) + " accepted a sample it cannot send: " + e.what());
    }
    OW_FUZZ_CHECK(!sent.empty(), std::string(v.name) + " does not serialize what it accepted");
    for (const Vendor<T>& w : vendors) {
      T back;
      OW_FUZZ_CHECK(w.decode(sent.data(), sent.size(), back),
                    std::string(w.name) + " refuses what " + v.name + " sends");
      OW_FUZZ_CHECK(v.encode(back) == sent,
                    std::string(w.name) + " reads another sample than " + v.name + " sent");
    }
  }
}

template <std::size_t... I>
void Dispatch(std::size_t type, const std::uint8_t* data, std::size_t size,
              std::index_sequence<I...>) {
  ((type == I ? Check<std::tuple_element_t<I, Topics>>(data, size) : void()), ...);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return -1;
  constexpr std::size_t kTypes = std::tuple_size_v<Topics>;
  Dispatch(data[0] % kTypes, data + 1, size - 1, std::make_index_sequence<kTypes>());
  return 0;
}
