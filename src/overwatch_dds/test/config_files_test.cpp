// The shipped vendor configs: the loopback defaults keep everything on 127.0.0.1 / lo, and the
// LAN variants parse. (The LAN files are never used to create a participant here: that would
// send discovery to their example addresses.)
#include <fstream>
#include <regex>
#include <sstream>

#include <fastrtps/xmlparser/XMLParser.h>
#include <fastrtps/xmlparser/XMLTree.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

std::string ConfigDir() { return OVERWATCH_DDS_TEST_CONFIG_DIR; }

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Every IP address the file names, outside comments.
std::vector<std::string> Addresses(const std::string& xml) {
  const std::string text = std::regex_replace(xml, std::regex("<!--[\\s\\S]*?-->"), "");
  std::vector<std::string> out;
  const std::regex address(R"((\d+\.\d+\.\d+\.\d+))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), address);
       it != std::sregex_iterator(); ++it) {
    out.push_back((*it)[1]);
  }
  return out;
}

// Parses with Fast DDS's XML parser, which also registers the file's transport descriptors
// process-wide: parse each file once, and only files whose transport ids no other file uses.
bool FastDdsParses(const std::string& file) {
  eprosima::fastrtps::xmlparser::up_base_node_t root;
  return eprosima::fastrtps::xmlparser::XMLParser::loadXML(file, root) ==
         eprosima::fastrtps::xmlparser::XMLP_ret::XML_OK;
}

TEST(ConfigFiles, FastDdsLoopbackNamesOnlyLoopback) {
  const std::string xml = Read(ConfigFile(Vendor::kFastDds));
  const auto addresses = Addresses(xml);
  EXPECT_FALSE(addresses.empty());
  for (const auto& a : addresses) EXPECT_EQ(a, "127.0.0.1");
  EXPECT_NE(xml.find("<useBuiltinTransports>false</useBuiltinTransports>"), std::string::npos);
  EXPECT_NE(xml.find("<interfaceWhiteList>"), std::string::npos);
  // Not parsed here: Fast DDS's parser registers transport ids process-wide, and a second
  // registration of the same id is an error (every participant test loads this file).
}

TEST(ConfigFiles, CycloneLoopbackUsesLoWithoutMulticast) {
  const std::string xml = Read(ConfigFile(Vendor::kCycloneDds));
  for (const auto& a : Addresses(xml)) EXPECT_EQ(a, "127.0.0.1");
  EXPECT_NE(xml.find("<NetworkInterface name=\"lo\" multicast=\"false\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(ConfigFile(Vendor::kCycloneDds).c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_STREQ(doc.RootElement()->Name(), "CycloneDDS");
}

TEST(ConfigFiles, LanVariantsParse) {
  EXPECT_TRUE(FastDdsParses(ConfigDir() + "/fastdds_lan.xml"));
  EXPECT_TRUE(FastDdsParses(ConfigDir() + "/fastdds_lan_discovery_server.xml"));
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile((ConfigDir() + "/cyclonedds_lan.xml").c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_STREQ(doc.RootElement()->Name(), "CycloneDDS");
  EXPECT_FALSE(FastDdsParses(ConfigDir() + "/cyclonedds_lan.xml"));  // the check can fail
}

}  // namespace
}  // namespace overwatch::dds::test
