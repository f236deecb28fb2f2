// `overwatch`: the product's command line. Subcommands: mission (see docs/mission.md).
#include <iostream>

#include "overwatch/mission/mission_cli.hpp"

int main(int argc, char** argv) {
  return overwatch::mission::RunOverwatch(argc, argv, std::cout, std::cerr);
}
