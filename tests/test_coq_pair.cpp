// The per-pair development pair.v: the data written once and exactly, the Q-tables of the
// qstar certificates, which verdict gets which theorem, and what is refused. Whether pair.v
// proves its claims is tested by coqc (tests/coq_mutations.sh, coq_proofs_and_certificates).
#include <catch2/catch.hpp>

#include <stdexcept>

#include "test_support.hpp"
#include "ttql/coq/coq_pair.hpp"
#include "ttql/pipeline/certify_pair.hpp"

using namespace ttql;
using test::Q;

namespace {

using test::hand_pair;

std::vector<Certificate> certify(const MdpPair& p) {
  CertifyOptions o;
  o.rates = false;
  return certify_pair(p, "0", o, nullptr).certificates;
}

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

}  // namespace

TEST_CASE("pair.v states the data once, as integer rows over each row's least common denominator, in words") {
  const MdpPair p = hand_pair();
  const CoqScript v = coq_pair_development(p, certify(p));
  CHECK(v.file == "pair.v");
  CHECK(has(v.text, "From Coq Require Import PrimInt63.\nFrom TTQL Require Import Bellman Existence Prop1 Data Chain Words.\n"));
  CHECK(has(v.text, "Definition P2 : list (list row) := [\n  [wrow 1 [: 1; 0 :];\n   wrow 1 [: 0; 1 :]];\n"
                    "  [wrow 1 [: 0; 1 :];\n   wrow 5 [: 3; 2 :]]]."));
  CHECK(has(v.text, "Definition r2 : list row := [\n  wrow 10 [: 9; 0 :];\n  wrow 2 [: 0; 1 :]]."));
  CHECK(has(v.text, "Definition D2 : mdpZ := {| z_states := 2; z_actions := 2; z_trans := P2; z_reward := r2; "
                    "z_discount := (3 # 5)%Q |}."));
  // The source's Q* by hand: Q(0,0) = 1 + V(0)/2 = 2, Q(1,1) = 1/2 + (V(0) + V(1))/4 = 4/3, the others 2/3.
  CHECK(has(v.text, "Definition q_P1_r1_g1 : tableZ := wtable 3 [\n  [: 6; 2 :];\n  [: 2; 4 :]]."));
  CHECK(has(v.text, "Theorem qstar_P1_r1_g1 : forall s a, (s < 2)%nat -> (a < 2)%nat -> Qstar (mdp_ofZ D1) (s, a)"));
  // Eight distinct corners: eight tables, no corner rewritten into another.
  CHECK_FALSE(has(v.text, "Lemma same_"));
  // rho is the residual radius itself, computed once where a verdict first needs it (no Eval, no literal).
  CHECK(has(v.text, "Definition rho_P2_r1_g2 : Q := radiusZ (C Target Source Target) q_P2_r1_g2."));
  CHECK(has(v.text, "Lemma encl_P2_r1_g2 : qstar_within (C Target Source Target) q_P2_r1_g2 rho_P2_r1_g2 = true.\n"
                    "Proof. apply qstar_within_self. vm_cast_no_check (eq_refl true). Qed."));
  CHECK_FALSE(has(v.text, "Eval"));
  CHECK(v.not_covered.empty());
  CHECK_FALSE(has(v.text, "hand-pair"));  // a pair's name could hold a word the script check refuses
  // No literal for Delta or a norm: computed from the data and the tables.
  // The table distance once for lo and hi (delta_loZ, delta_hiZ unfolded), each norm once.
  CHECK(has(v.text, "Definition dist_pair : Q := table_distZ (z_states D1) (z_actions D1) q_P1_r1_g1 q_P2_r2_g2.\n"
                    "Definition lo_pair : Q := (dist_pair - rho_P1_r1_g1 - rho_P2_r2_g2)%Q.\n"));
  CHECK(has(v.text, "Definition trans_induced_P1_P2 : Q := trans_distZ Induced (cornerZ D1 D2 Source Source Source) "
                    "(cornerZ D1 D2 Target Source Source).  (* computed once *)\n"));
  CHECK(has(v.text, "Definition norms_pair : pair_norms := {| pn_reward_dist := reward_dist_r1_r2; "
                    "pn_reward_norm1 := reward_norm_r1; pn_reward_norm2 := reward_norm_r2;\n"
                    "  pn_trans_induced := trans_induced_P1_P2; pn_trans_entrywise := trans_entrywise_P1_P2 |}.\n"));
  CHECK(has(v.text, "exact_no_check (pair_normsZ_corners D1 D2 Source Source Source Target Target Target)].\n"));
  // A norm shared by two pairs of corners is defined once.
  const auto first = v.text.find("Definition trans_induced_P1_P1 ");
  CHECK(first != std::string::npos);
  CHECK(v.text.find("Definition trans_induced_P1_P1 ", first + 1) == std::string::npos);
  // delta.json's enclosure, Delta = |Q2*(1,1) - Q1*(1,1)| = 655/380 - 4/3 = 89/228 by hand, proven from the computed one.
  CHECK(has(v.text, "Theorem delta_certificate : (Q2R (89 # 228)%Q <= Delta M1 M2 <= Q2R (89 # 228)%Q)%R.  (* delta.json *)\n"
                    "Proof. apply (delta_within_of _ _ _ _ _ _ _ ok_pair)."));
}

TEST_CASE("pair.v shares a component equal to the source's and rewrites corners with the same data") {
  MdpPair p = hand_pair();
  p.target.rows = p.source.rows;  // only r and gamma differ
  const CoqScript v = coq_pair_development(p, certify(p));
  CHECK_FALSE(has(v.text, "Definition P2 "));
  CHECK(has(v.text, "z_trans := P1; z_reward := r2;"));
  CHECK(has(v.text, "Lemma same_P2_r2_g2 : D2 = D2.") == false);
  CHECK(has(v.text, "Lemma same_P2_r1_g1 : (C Target Source Source) = D1. Proof. reflexivity. Qed."));
  // A P step joins two corners with the same data: Delta = 0, no Q* needed.
  CHECK(has(v.text, "Definition lo_P_P1_r1_g1_induced : Q := 0%Q."));
  CHECK(has(v.text, "Proof. rewrite same_P2_r1_g1. apply (step_holds_of _ _ _ _ _ _ _ ok_P_P1_r1_g1_induced)."));
}

TEST_CASE("pair.v: a violated verdict is proven as rhs < Delta, an undecided one gets no theorem") {
  const MdpPair p = hand_pair();
  std::vector<Certificate> in = certify(p);
  std::size_t prop1 = 0, chain = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i].file == "prop1-g1-g2-r1-r2-entrywise.json") prop1 = i;
    if (in[i].file == "prop1.chain-r-P-gamma-induced.json") chain = i;
  }
  REQUIRE(prop1 > 0);
  REQUIRE(chain > 0);
  in[prop1].verdict = Verdict::violated;  // false here, so coqc would reject it (tests/coq_mutations.sh)
  in[chain].verdict = Verdict::undecided;
  const CoqScript v = coq_pair_development(p, in);
  CHECK(has(v.text, "Theorem prop1_g1_g2_r1_r2_entrywise : (prop1_rhs Entrywise M1 M2 {| gamma_p := Source; gamma_pp := "
                    "Target; r_p := Source; r_pp := Target |} < Delta M1 M2)%R.\nProof. apply (prop1_fails_of "));
  CHECK_FALSE(has(v.text, "prop1_chain_r_P_gamma_induced"));
  REQUIRE(v.not_covered.size() == 1);
  CHECK(v.not_covered[0] == "prop1.chain-r-P-gamma-induced.json: undecided, no theorem in pair.v");
  // The induced chains hold for every pair (prop1_ordered): no enclosure needed.
  CHECK(has(v.text, "Theorem prop1_chain_P_r_gamma_induced : (Delta M1 M2 <= chain_bound Induced M1 M2 P_r_gamma)%R.\n"
                    "Proof. apply chain_holds_induced; vm_compute; reflexivity. Qed."));
}

TEST_CASE("pair.v when source and target are one MDP: Delta = 0 and the target rewritten to the source") {
  MdpPair p = hand_pair();
  p.target = p.source;
  const CoqScript v = coq_pair_development(p, certify(p));
  CHECK(has(v.text, "z_trans := P1; z_reward := r1;"));
  CHECK(has(v.text, "Definition lo_pair : Q := 0%Q."));
  CHECK(has(v.text, "Theorem delta_enclosed : (Q2R lo_pair <= Delta M1 M2 <= Q2R hi_pair)%R.\n"
                    "Proof. unfold M2. rewrite same_P2_r2_g2. exact"));
  // One table for the one MDP, though two qstar certificates name it.
  CHECK(v.text.find("Definition q_") == v.text.rfind("Definition q_"));
}

TEST_CASE("pair.v refuses certificates whose qstar tables do not cover a corner a verdict names") {
  const MdpPair p = hand_pair();
  std::vector<Certificate> in = certify(p);
  in.erase(std::remove_if(in.begin(), in.end(), [](const Certificate& i) { return i.file == "qstar-P2-r1-g1.json"; }), in.end());
  CHECK_THROWS_AS(coq_pair_development(p, in), std::logic_error);
}

TEST_CASE("pair.v's table is the midpoint of each certified enclosure over one denominator") {
  const MdpPair p = hand_pair();
  std::vector<Certificate> in = certify(p);
  for (auto& i : in)
    if (i.file == "qstar-source.json") {
      i.large_text = nullptr;  // the grid below replaces the certified one
      i.details["q"] = Json::array({Json::array({Json{{"lo", "1"}, {"hi", "3"}}, Json{{"lo", "1/2"}, {"hi", "1/2"}}}),
                                    Json::array({Json{{"lo", "0"}, {"hi", "1/3"}}, Json{{"lo", "-1"}, {"hi", "1"}}})});
      i.details["witness"] = Json{{"kind", "residual"}};
    }
  const CoqScript v = coq_pair_development(p, in);
  CHECK(has(v.text, "Definition q_P1_r1_g1 : tableZ := wtable 6 [\n  [: 12; 3 :];\n  [: 1; 0 :]]."));
  CHECK_FALSE(has(v.text, "Theorem qstar_P1_r1_g1 "));  // an enclosure, not Q* itself
}

// The same numbers as Words.v's zs_of_examples, which checks in Coq that they decode back.
TEST_CASE("pair.v's words: negative numbers set 2^61, each limb above the last 61 bits is 2^62 + limb") {
  const MdpPair p = hand_pair();
  std::vector<Certificate> in = certify(p);
  auto e = [](const char* x) { return Json{{"lo", x}, {"hi", x}}; };
  for (auto& i : in)
    if (i.file == "qstar-source.json") {
      i.large_text = nullptr;
      i.details["q"] = Json::array({Json::array({e("-5"), e("2305843009213693955")}),
                                    Json::array({e("-2305843009213693955"), e("0")})});
      i.details["witness"] = Json{{"kind", "residual"}};
    }
  const CoqScript v = coq_pair_development(p, in);
  CHECK(has(v.text, "Definition q_P1_r1_g1 : tableZ := wtable 1 [\n  [: 2305843009213693957; 4611686018427387905; 3 :];\n"
                    "  [: 4611686018427387905; 2305843009213693955; 0 :]]."));
}

TEST_CASE("the coq files of a pair: pair.v, and none for a pair too large for coqc") {
  const MdpPair p = hand_pair();
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> notes;
  add_pair_coq_scripts(p, certify(p), {}, files, notes);
  REQUIRE(files.size() == 1);
  CHECK(files[0].first == "pair.v");
  CHECK(notes.empty());
  MdpPair big;  // only the sizes matter: the limit is checked before anything is read
  big.source.states = big.target.states = 51;
  big.source.actions = big.target.actions = 50;  // 51 * 50 * 51 = 130,050 entries, just above 50x50's 125,000
  files.clear();
  add_pair_coq_scripts(big, {}, {}, files, notes);
  CHECK(files.empty());
  REQUIRE(notes.size() == 1);
  CHECK_THAT(notes[0], Catch::StartsWith("pair.v: not written: |S| |A| |S| = 130050 transition entries, above the 125000"));
}
