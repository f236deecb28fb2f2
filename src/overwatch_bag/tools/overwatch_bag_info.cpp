// overwatch_bag_info FILE: prints what is in an MCAP bag (bag_info.hpp). Exit 0; 2 for a file
// that cannot be read, with one line on stderr naming it.
#include <iostream>

#include "overwatch/bag/bag_info.hpp"
#include "overwatch/bag/mcap_writer.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: overwatch_bag_info FILE.mcap\n";
    return 2;
  }
  try {
    std::cout << overwatch::bag::FormatBagInfo(overwatch::bag::DescribeBagFile(argv[1]));
    return 0;
  } catch (const overwatch::bag::McapError& e) {
    std::cerr << argv[1] << ": " << e.what() << "\n";
  } catch (const overwatch::bag::BagIoError& e) {
    std::cerr << e.what() << "\n";
  }
  return 2;
}
