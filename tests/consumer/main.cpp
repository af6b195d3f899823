// Certifies a pair through ttql's installed public API and checks Delta exactly:
//   consumer PAIR.json EXPECTED_DELTA    (exit 0 iff Delta's enclosure is the point EXPECTED_DELTA)
#include <iostream>

#include "ttql/core/rational.hpp"
#include "ttql/core/sha256.hpp"
#include "ttql/mdp/input_file.hpp"
#include "ttql/mdp/pair_reader.hpp"
#include "ttql/pipeline/certify_pair.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: consumer PAIR.json EXPECTED_DELTA\n";
    return 2;
  }
  const std::string bytes = ttql::read_pair_input(argv[1], std::size_t{1} << 20);
  const ttql::MdpPair pair = ttql::read_mdp_pair(bytes, ttql::ParseOptions{});
  ttql::CertifyOptions options;
  options.rates = false;
  const ttql::PairResult result = ttql::certify_pair(pair, ttql::sha256_hex(bytes), options, nullptr);
  for (const auto& in : result.instances) {
    if (in.theorem != "delta") continue;
    const std::string lo = ttql::to_rational_string(in.lhs.lo), hi = ttql::to_rational_string(in.lhs.hi);
    std::cout << "Delta in [" << lo << ", " << hi << "]\n";
    return lo == argv[2] && hi == argv[2] ? 0 : 1;
  }
  std::cerr << "no delta instance\n";
  return 1;
}
