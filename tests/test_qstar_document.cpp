// The qstar certificate's Q* grid, written straight to text, against the JSON library's own
// printing of the same value, and against Q* of a pair solved by hand.
#include <catch2/catch.hpp>

#include "test_support.hpp"
#include "ttql/pipeline/certify_pair.hpp"

using namespace ttql;
using test::Q;

namespace {
using test::hand_pair;

std::vector<Certificate> qstar_instances_of(const MdpPair& p, SolveMode mode) {
  CertifyOptions o;
  o.rates = false;
  o.mode = mode;
  std::vector<Certificate> out;
  for (auto& in : certify_pair(p, "0", o, nullptr).certificates)
    if (in.theorem == "qstar") out.push_back(std::move(in));
  return out;
}

// What the certificate's text must be: the library's dump with the grid as a JSON value.
std::string library_text(const CertHeader& h, const Certificate& in) {
  Json j = certificate_json(h, in);
  j["q"] = certificate_details(in).at("q");
  return dump_document(j);
}
}  // namespace

TEST_CASE("the Q* grid's text is what the JSON library prints, exact and enclosed, 1 to 3 actions") {
  const CertHeader h{"0", "p", false};
  std::mt19937_64 rng(7);
  for (std::size_t actions : {1, 2, 3})
    for (SolveMode mode : {SolveMode::exact, SolveMode::enclose}) {
      MdpPair p;
      p.name = "p";
      p.source = test::random_mdp(rng, 4, actions);
      p.target = test::random_mdp(rng, 4, actions);
      const auto qs = qstar_instances_of(p, mode);
      REQUIRE(qs.size() >= 2);
      for (const auto& in : qs) {
        REQUIRE(in.details.at("q").is_null());  // the grid is not held
        const std::string text = certificate_text(h, in);
        CHECK(text == library_text(h, in));
        CHECK(Json::parse(text).at("q").size() == 4);
      }
    }
}

TEST_CASE("the Q* grid of the hand pair's source is Q* solved by hand") {
  // gamma = 1/2: V(0) = 2 (stay, reward 1), V(1) = 4/3 (the coin action, 1/2 + (2 + V(1))/4).
  const auto qs = qstar_instances_of(hand_pair(), SolveMode::exact);
  const Certificate& source = qs.at(0);
  REQUIRE(source.params.at("mdp") == "source");
  const Json q = Json::parse(certificate_text(CertHeader{"0", "hand-pair", false}, source)).at("q");
  const char* expected[2][2] = {{"2", "2/3"}, {"2/3", "4/3"}};
  for (int s = 0; s < 2; ++s)
    for (int a = 0; a < 2; ++a) {
      CHECK(q[s][a].at("lo") == expected[s][a]);
      CHECK(q[s][a].at("hi") == expected[s][a]);
    }
}

TEST_CASE("an instance without a large member is printed by the library alone") {
  Certificate in;
  in.theorem = "delta";
  in.params = Json::object();
  in.details = Json{{"q", nullptr}};
  const CertHeader h{"0", "p", false};
  CHECK(certificate_text(h, in) == dump_document(certificate_json(h, in)));
  in.large_key = "missing";
  in.large_text = [](std::string& out) { out += "1"; };
  CHECK_THROWS_AS(certificate_text(h, in), std::logic_error);
}
