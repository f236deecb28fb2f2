#include "test_support.hpp"

namespace overwatch::dds::test {

std::string ConfigFile(Vendor vendor) {
  const std::string dir = OVERWATCH_DDS_TEST_CONFIG_DIR;
  switch (vendor) {
    case Vendor::kFastDds: return dir + "/fastdds_loopback.xml";
    case Vendor::kCycloneDds: return dir + "/cyclonedds_loopback.xml";
  }
  return {};
}

ParticipantOptions Options(Vendor vendor, int domain_id, const std::string& name) {
  ParticipantOptions options;
  options.vendor = vendor;
  options.domain_id = domain_id;
  options.name = name;
  options.config_file = ConfigFile(vendor);
  return options;
}

msgs::Image MakeImage(std::mt19937& rng, std::uint32_t width, std::uint32_t height) {
  msgs::Image image;
  FillSample(rng, image.header);
  image.width = width;
  image.height = height;
  image.encoding = "rgb8";
  image.step = 3 * width;
  image.data.resize(static_cast<std::size_t>(image.step) * height);
  std::uniform_int_distribution<int> byte(0, 255);
  for (auto& b : image.data) b = static_cast<std::uint8_t>(byte(rng));
  return image;
}

}  // namespace overwatch::dds::test
