#include <iostream>

#include "app/cli.h"

int main(int argc, char** argv) {
  return crashfit::app::run_cli(std::vector<std::string>(argv, argv + argc), std::cout, std::cerr);
}
