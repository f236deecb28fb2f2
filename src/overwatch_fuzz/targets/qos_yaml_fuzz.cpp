// ParseOfferedQosProfiles on any text (ros2_bag.hpp: the YAML rosbag2 stores in a channel's
// offered_qos_profiles). The contract: std::invalid_argument with a one-line message naming
// the key, or profiles that OfferedQosProfilesYaml writes back to a text that parses to the
// same profiles (and writes to the same text again).
// Structure-aware: linked with the YAML mutator; seeded with what the writer produces.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include "fuzz_check.hpp"
#include "overwatch/bag/ros2_bag.hpp"

using namespace overwatch;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<bag::RecordedQos> profiles;
  try {
    profiles = bag::ParseOfferedQosProfiles(text);
  } catch (const std::invalid_argument& e) {
    fuzz::ExpectOneLine(e, "ParseOfferedQosProfiles");
    return 0;
  } catch (const std::exception& e) {
    fuzz::Fail(std::string("ParseOfferedQosProfiles threw ") + typeid(e).name() +
               ", not std::invalid_argument: " + e.what());
  }
  const std::string yaml = bag::OfferedQosProfilesYaml(profiles);
  std::vector<bag::RecordedQos> again;
  try {
    again = bag::ParseOfferedQosProfiles(yaml);
  } catch (const std::exception& e) {
    fuzz::Fail(std::string("the written profiles do not parse: ") + e.what());
  }
  OW_FUZZ_CHECK(again == profiles, "the profiles change through write and parse: " +
                                       fuzz::Printable(yaml, 400));
  OW_FUZZ_CHECK(bag::OfferedQosProfilesYaml(again) == yaml, fuzz::Printable(yaml, 400));
  return 0;
}
