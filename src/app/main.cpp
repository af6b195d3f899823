#include <iostream>

#include "ttql/app/cli.hpp"
#include "ttql/core/huge_pages.hpp"

int main(int argc, char** argv) {
  ttql::reexec_with_huge_pages(argv);
  return ttql::run_cli(argc, argv, std::cout, std::cerr);
}
