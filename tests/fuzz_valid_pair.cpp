// ttql-fuzz-pair SEED: a seeded random *valid* ttql-mdp-pair/1 document on stdout, for the
// fuzz campaign on valid input (tests/fuzz_valid_input.sh, docs/testing.md). 1-8 states,
// 1-4 actions; rewards mostly in [0, 1], in some pairs extreme (1e-300, 1e300, 1e400, huge
// integers and fractions); gamma from 0 to 1 - 10^-12, some with hundreds of digits; dense
// and sparse rows; decimals and fractions, as JSON numbers and as strings. Same seed, same text, on every machine: only
// the mt19937_64 engine is used, never the standard library's distributions.
#include <cstdint>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  std::uint64_t below(std::uint64_t n) { return rng_() % n; }  // n small: the bias is negligible
  bool percent(unsigned p) { return below(100) < p; }
  std::string digits(std::size_t count, bool leading_nonzero) {
    std::string s;
    for (std::size_t i = 0; i < count; ++i) s += static_cast<char>('0' + (i == 0 && leading_nonzero ? 1 + below(9) : below(10)));
    return s;
  }

 private:
  std::mt19937_64 rng_;
};

std::string quoted(const std::string& s) { return "\"" + s + "\""; }
// A decimal or exponent text as a JSON number or as a string (both are read exactly).
std::string either(Draw& d, const std::string& text) { return d.percent(50) ? text : quoted(text); }

std::string gamma_text(Draw& d) {
  switch (d.below(7)) {
    case 6: return either(d, "0." + d.digits(20 + d.below(380), false));  // a long decimal: c's text is long too
    case 0: return either(d, "0");
    case 1: return either(d, "0." + d.digits(1 + d.below(4), false));
    case 2: {  // p/q in [0, 1)
      const std::uint64_t q = 1 + d.below(1000), p = d.below(q);
      return quoted(std::to_string(p) + "/" + std::to_string(q));
    }
    case 3: return either(d, "0." + std::string(1 + d.below(12), '9'));  // 1 - 10^-k, k <= 12
    case 4: {  // 1 - 1/q for q up to 10^12
      const std::uint64_t q = 2 + d.below(1000000000000ULL);
      return quoted(std::to_string(q - 1) + "/" + std::to_string(q));
    }
    default: return either(d, "0.9" + d.digits(1 + d.below(3), false));
  }
}

std::string reward_text(Draw& d, bool extreme) {
  if (extreme && d.percent(60)) {
    switch (d.below(9)) {
      case 0: return either(d, "1e-300");
      case 1: return either(d, "1e300");
      case 2: return either(d, "-1e300");
      case 3: return "1e400";  // beyond double range, as a JSON number
      case 4: return either(d, "9e307");
      case 5: return d.digits(20 + d.below(100), true);  // a huge integer, as a JSON number
      case 6: return quoted(d.digits(30 + d.below(60), true) + "/" + d.digits(1 + d.below(40), true));
      case 7: return either(d, "5e-324");
      default: return either(d, "1e-" + std::to_string(300 + d.below(100)));
    }
  }
  switch (d.below(5)) {
    case 0: return either(d, d.percent(50) ? "0" : "1");
    case 1: return either(d, "0." + d.digits(1 + d.below(6), false));
    case 2: {
      const std::uint64_t q = 1 + d.below(1000), p = d.below(q + 1);
      return quoted(std::to_string(p) + "/" + std::to_string(q));
    }
    case 3: return either(d, "0." + d.digits(1 + d.below(2), false) + "e0");
    default: return either(d, "0.5");
  }
}

// One transition row over S states: a random non-empty support, probabilities as fractions
// w/T or as decimals with 3 digits summing to exactly 1; dense (zeros written) or sparse.
std::string row_text(Draw& d, std::size_t S) {
  std::vector<std::uint64_t> w(S, 0);
  const bool full = d.percent(40);
  for (std::size_t s = 0; s < S; ++s)
    if (full || d.percent(40)) w[s] = 1 + d.below(9);
  w[d.below(S)] += 1 + d.below(9);  // never empty
  std::vector<std::string> p(S, "0");
  if (d.percent(50)) {
    std::uint64_t total = 0;
    for (auto x : w) total += x;
    for (std::size_t s = 0; s < S; ++s)
      if (w[s]) p[s] = quoted(std::to_string(w[s]) + "/" + std::to_string(total));
  } else {  // 1000ths: cut [0, 1000] among the support
    std::vector<std::size_t> support;
    for (std::size_t s = 0; s < S; ++s)
      if (w[s]) support.push_back(s);
    std::uint64_t left = 1000;
    for (std::size_t k = 0; k < support.size(); ++k) {
      const std::uint64_t share = k + 1 == support.size() ? left : 1 + d.below(left - (support.size() - k - 1));
      left -= share;
      const std::string text = share == 1000 ? "1" : "0." + std::string(share < 10 ? "00" : share < 100 ? "0" : "") + std::to_string(share);
      p[support[k]] = either(d, text);
    }
  }
  std::string out;
  if (d.percent(50)) {
    out = "[";
    for (std::size_t s = 0; s < S; ++s) out += (s ? ", " : "") + p[s];
    return out + "]";
  }
  out = "{";
  bool first = true;
  for (std::size_t s = 0; s < S; ++s)
    if (p[s] != "0") {
      out += (first ? "" : ", ") + quoted(std::to_string(s)) + ": " + p[s];
      first = false;
    }
  return out + "}";
}

std::string mdp_text(Draw& d, std::size_t S, std::size_t A, bool extreme) {
  std::string reward = "[", transition = "[";
  for (std::size_t s = 0; s < S; ++s) {
    reward += s ? ", [" : "[";
    transition += s ? ",\n    [" : "[";
    for (std::size_t a = 0; a < A; ++a) {
      reward += (a ? ", " : "") + reward_text(d, extreme);
      transition += (a ? ", " : "") + row_text(d, S);
    }
    reward += "]";
    transition += "]";
  }
  return "{\"gamma\": " + gamma_text(d) + ",\n   \"reward\": " + reward + "],\n   \"transition\": " + transition + "]}";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: ttql-fuzz-pair SEED\n";
    return 2;
  }
  const std::uint64_t seed = std::stoull(argv[1]);
  Draw d(seed);
  const std::size_t S = 1 + d.below(8), A = 1 + d.below(4);
  const bool extreme = d.percent(25);
  const std::string source = mdp_text(d, S, A, extreme);
  // Sometimes the target is the source (Delta = 0, c = 0) or shares its data.
  const std::string target = d.percent(10) ? source : mdp_text(d, S, A, extreme && d.percent(50));
  std::cout << "{\"format\": \"ttql-mdp-pair/1\", \"name\": \"fuzz-" << seed << "\",\n \"source\": " << source
            << ",\n \"target\": " << target << "}\n";
  return 0;
}
