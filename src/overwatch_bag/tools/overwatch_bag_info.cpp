// overwatch_bag_info FILE: prints what is in an MCAP bag (bag_info.hpp). Exit 0; 2 for a file
// that cannot be read or bad arguments, with one line on stderr naming it.
#include <iostream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "overwatch/bag/bag_info.hpp"
#include "overwatch/bag/mcap_writer.hpp"
#include "overwatch/log/log.hpp"

int main(int argc, char** argv) {
  std::string file;
  std::string log_level;
  CLI::App app("overwatch_bag_info: what is in an MCAP bag");
  app.add_option("file", file, "the bag (.mcap)")->required();
  overwatch::log::AddLogLevelOption(app, log_level);
  if (const auto code = overwatch::log::ParseAndInit(app, argc, argv, "overwatch_bag_info", log_level)) {
    return *code;
  }
  try {
    std::cout << overwatch::bag::FormatBagInfo(overwatch::bag::DescribeBagFile(file));
    return 0;
  } catch (const overwatch::bag::McapError& e) {
    std::cerr << file << ": " << e.what() << "\n";
  } catch (const overwatch::bag::BagIoError& e) {
    std::cerr << e.what() << "\n";
  }
  return 2;
}
