// The campaign spec reader (ttql-campaign/1): the order and ids of the tasks, and every rule's
// refusal (exit 2, the JSON pointer and the reason, nothing written).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "cli_support.hpp"
#include "temp_dir.hpp"
#include "ttql/campaign/campaign_spec.hpp"
#include "ttql/campaign/campaign_summary.hpp"
#include "ttql/campaign/campaign_task_run.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/core/input_error.hpp"
#include "ttql/core/sha256.hpp"
#include "ttql/mdp/random_mdp.hpp"

namespace {

const std::string kDemo =
    R"({"format": "ttql-campaign/1", "name": "demo", "generate": {"states": [5, 8], "actions": [2], "differ": ["r", "P"], "distance": ["0.05"], "seed": "1..3"}, "options": ["--no-rates"]})";

// The InputError's what() for `text`, or "" if it is accepted.
std::string refusal(const std::string& text) {
  try {
    ttql::read_campaign_spec(text, ".");
  } catch (const ttql::InputError& e) {
    return e.what();
  }
  return "";
}

std::string with_generate(const std::string& generate, const std::string& rest = "") {
  return R"({"format": "ttql-campaign/1", "name": "t", "generate": )" + generate + rest + "}";
}

}  // namespace

TEST_CASE("campaign spec: the demo's tasks in the documented order with stable ids", "[campaign]") {
  const ttql::CampaignSpec spec = ttql::read_campaign_spec(kDemo, ".");
  REQUIRE(spec.name == "demo");
  REQUIRE(spec.sha256 == ttql::sha256_hex(kDemo));
  REQUIRE(spec.options == std::vector<std::string>{"--no-rates"});
  REQUIRE(spec.tasks.size() == 12);
  // states outermost, then actions, successors, gamma, differ, distance; the seed innermost.
  const char* expected[] = {"n5-a2-g0.9-r-d0.05-s1", "n5-a2-g0.9-r-d0.05-s2", "n5-a2-g0.9-r-d0.05-s3",
                            "n5-a2-g0.9-P-d0.05-s1", "n5-a2-g0.9-P-d0.05-s2", "n5-a2-g0.9-P-d0.05-s3",
                            "n8-a2-g0.9-r-d0.05-s1", "n8-a2-g0.9-r-d0.05-s2", "n8-a2-g0.9-r-d0.05-s3",
                            "n8-a2-g0.9-P-d0.05-s1", "n8-a2-g0.9-P-d0.05-s2", "n8-a2-g0.9-P-d0.05-s3"};
  for (std::size_t i = 0; i < 12; ++i) {
    CHECK(spec.tasks[i].index == i);
    CHECK(spec.tasks[i].id == expected[i]);
    CHECK(spec.tasks[i].cell == i / 3);
  }
  REQUIRE(spec.cells.size() == 4);
  CHECK(spec.cells[1] == "states=5,actions=2,successors=0,gamma=0.9,differ=P,distance=0.05");
  // A task's pair is the generator's, with the id as its name (what ttql-gen-pair --name writes).
  const ttql::CampaignTask& t = spec.tasks[4];
  REQUIRE(t.generated);
  CHECK(t.generated->seed == 2);
  CHECK(t.generated->states == 5);
  CHECK(t.generated->actions == 2);
  CHECK(t.generated->differ == "P");
  CHECK(t.generated->distance == ttql::Rational(1, 20));
  CHECK(t.generated->gamma == ttql::Rational(9, 10));
  ttql::RandomPairSpec r{2, 5, 2, ttql::Rational(9, 10), "P", ttql::Rational(1, 20), "n5-a2-g0.9-P-d0.05-s2", 0};
  CHECK(ttql::task_pair_bytes(t) == ttql::random_pair_document(r));
  // Ids do not depend on the position: a longer seed range keeps every earlier id.
  std::string longer = kDemo;
  longer.replace(longer.find("1..3"), 4, "0..3");
  const ttql::CampaignSpec more = ttql::read_campaign_spec(longer, ".");
  REQUIRE(more.tasks.size() == 16);
  CHECK(more.tasks[1].id == "n5-a2-g0.9-r-d0.05-s1");
}

TEST_CASE("campaign spec: listed pair files, one cell, ids from the file names", "[campaign]") {
  const ttql::CampaignSpec spec = ttql::read_campaign_spec(
      R"({"format": "ttql-campaign/1", "name": "l", "pairs": ["a/hand-pair.json", "omega.json"]})", "/x");
  REQUIRE(spec.tasks.size() == 2);
  CHECK(spec.tasks[0].id == "hand-pair");
  CHECK(spec.tasks[0].file == std::filesystem::path("/x/a/hand-pair.json"));
  CHECK(spec.tasks[1].id == "omega");
  CHECK(spec.cells == std::vector<std::string>{"pairs"});
  CHECK_THAT(refusal(R"({"format": "ttql-campaign/1", "name": "l", "pairs": ["a/p.json", "b/p.json"]})"),
             Catch::Contains("at /pairs/1: has the stem 'p' of /pairs/0"));
}

TEST_CASE("campaign spec: each rule refuses with its pointer and reason", "[campaign]") {
  using Catch::Contains;
  CHECK_THAT(refusal(R"({"format": "ttql-campaign/2", "name": "t", "pairs": ["a.json"]})"), Contains("at /format: must be \"ttql-campaign/1\""));
  CHECK_THAT(refusal(R"({"format": "ttql-campaign/1", "name": "t", "generat": {}})"), Contains("generate"));
  CHECK_THAT(refusal(R"({"format": "ttql-campaign/1", "name": "t"})"), Contains("exactly one of \"generate\""));
  CHECK_THAT(refusal(R"({"format": "ttql-campaign/1", "name": "t", "generate": {}, "pairs": []})"), Contains("exactly one of"));
  CHECK_THAT(refusal(R"({"format": "ttql-campaign/1", "name": "../x", "pairs": ["a.json"]})"), Contains("at /name: must be a string that"));
  CHECK_THAT(refusal(with_generate(R"({"stats": [5]})")), Contains("at /generate") && Contains("states"));
  CHECK_THAT(refusal(with_generate(R"({"states": []})")), Contains("at /generate/states: must hold at least one value"));
  CHECK_THAT(refusal(with_generate(R"({"states": [5, 0]})")), Contains("at /generate/states/1: must be a whole number in [1, 100000000]"));
  CHECK_THAT(refusal(with_generate(R"({"states": [5, 5.0]})")), Contains("at /generate/states/1: must be a whole number"));
  CHECK_THAT(refusal(with_generate(R"({"states": [5, 8, 5]})")), Contains("at /generate/states/2: repeats an earlier value"));
  CHECK_THAT(refusal(with_generate(R"({"distance": ["0.05", "0.050"]})")), Contains("at /generate/distance/1: repeats"));
  CHECK_THAT(refusal(with_generate(R"({"states": 5})")), Contains("at /generate/states"));
  CHECK_THAT(refusal(with_generate(R"({"differ": ["R"]})")), Contains("at /generate/differ/0: must be one of \"gamma\", \"r\", \"P\", \"all\""));
  CHECK_THAT(refusal(with_generate(R"({"gamma": ["1"]})")), Contains("at /generate/gamma/0: must be a discount factor in [0, 1)"));
  CHECK_THAT(refusal(with_generate(R"({"gamma": ["x"]})")), Contains("at /generate/gamma/0: is not an exact rational"));
  CHECK_THAT(refusal(with_generate(R"({"distance": ["2"]})")), Contains("at /generate/distance/0: must be a distance in [0, 1]"));
  CHECK_THAT(refusal(with_generate(R"({"gamma": ["0.5"], "differ": ["r", "gamma"], "distance": ["0.6"]})")),
             Contains("at /generate/distance/0: is more than the gamma 0.5"));
  CHECK_THAT(refusal(with_generate(R"({"states": [5], "successors": [6]})")), Contains("at /generate/successors/0: is more than the states 5"));
  CHECK_THAT(refusal(with_generate(R"({"states": [200000]})")), Contains("at /generate/states/0: is more than 100000"));
  CHECK_THAT(refusal(with_generate(R"({"seed": "3..1"})")), Contains("at /generate/seed: must be a range \"A..B\""));
  CHECK_THAT(refusal(with_generate(R"({"seed": 3})")), Contains("at /generate/seed: must be a range"));
  CHECK_THAT(refusal(with_generate(R"({"seed": "1..2000000"})")), Contains("at /generate/seed: holds more than 1000000 seeds"));
  CHECK_THAT(refusal(with_generate(R"({"states": [1,2,3,4,5,6,7,8,9,10], "seed": "1..200000"})")), Contains("at /generate: makes more than 1000000 tasks"));
  CHECK_THAT(refusal(with_generate("{}", R"(, "options": ["--out", "x"])")), Contains("at /options/0: --out is the campaign's own"));
  CHECK_THAT(refusal(with_generate("{}", R"(, "options": ["-q"])")), Contains("at /options/0: -q is the campaign's own"));
  CHECK_THAT(refusal(with_generate("{}", R"(, "options": ["--json"])")), Contains("at /options/0: --json is the campaign's own"));
  CHECK_THAT(refusal(with_generate("{}", R"(, "options": ["pair.json"])")), Contains("at /options/0: is not an option"));
  CHECK_THAT(refusal(with_generate("{}", R"(, "options": [3])")), Contains("at /options/0: must be a string"));
  CHECK(refusal(with_generate("{}", R"(, "options": ["--precision", "200", "--mode=exact"])")).empty());
}

TEST_CASE("campaign command: a refused spec or option is exit 2 and writes nothing", "[campaign]") {
  test::TempDir dir("campaign-cli");
  auto attempt = [&](const std::string& spec) {
    std::ofstream(dir / "spec.json") << spec;
    return test::run({"campaign", (dir / "spec.json").string(), "--out", (dir / "out").string()});
  };
  test::Run r = attempt(with_generate(R"({"states": [5, 5]})"));
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("spec.json: at /generate/states/1: repeats an earlier value"));
  CHECK_FALSE(std::filesystem::exists(dir / "out"));
  // Options the main job refuses are named before any task runs.
  r = attempt(with_generate(R"({"states": [5]})", R"(, "options": ["--no-ratse"])"));
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("at /options: the main job refuses them") && Catch::Contains("--no-ratse"));
  r = attempt(with_generate(R"({"states": [5]})", R"(, "options": ["--mode", "exakt"])"));
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("at /options") && Catch::Contains("exakt"));
  CHECK_FALSE(std::filesystem::exists(dir / "out"));
  // The spec inside the output directory: refused (a campaign directory never holds its input).
  std::filesystem::create_directory(dir / "inside");
  std::ofstream(dir / "inside" / "spec.json") << with_generate(R"({"states": [5]})");
  r = test::run({"campaign", (dir / "inside" / "spec.json").string(), "--out", (dir / "inside").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("is inside the output directory"));
  // A directory that is no campaign's.
  std::filesystem::create_directory(dir / "other");
  std::ofstream(dir / "other" / "mine.txt") << "mine";
  std::ofstream(dir / "s.json") << with_generate(R"({"states": [5]})");
  r = test::run({"campaign", (dir / "s.json").string(), "--out", (dir / "other").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("other: is not empty and holds no campaign.json: not a campaign directory"));
  CHECK(std::filesystem::directory_iterator(dir / "other")->path().filename() == "mine.txt");
  // Inside another campaign (its resume would replace a task directory whole): refused, and
  // nothing is created there (a merge: tests/campaign_paths.sh).
  std::filesystem::create_directories(dir / "outer" / "tasks" / "t");
  std::ofstream(dir / "outer" / "campaign.json") << "{}";
  r = test::run({"campaign", (dir / "s.json").string(), "--out", (dir / "outer/tasks/t/sub").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("is inside the campaign directory"));
  CHECK_FALSE(std::filesystem::exists(dir / "outer/tasks/t/sub"));
  CHECK(test::run({"campaign", (dir / "s.json").string(), "--shard", "3/3"}).code == 2);
  CHECK_THAT(test::run({"campaign", (dir / "s.json").string(), "--shard", "x"}).err, Catch::Contains("--shard must be I/N"));
}

namespace {

// A hand-made task summary.json: Delta's enclosure, the 6 induced chains' right-hand sides
// (one each, the rest 10), the pair's own counts.
std::string task_summary(const std::string& sha, const std::string& dlo, const std::string& dhi, const std::string& rhs_min,
                         int violated) {
  std::string instances = R"({"theorem": "delta", "params": {}, "verdict": "holds", "lhs": {"lo": ")" + dlo + R"(", "hi": ")" + dhi +
                          R"("}, "rhs": {"lo": "0", "hi": "0"}})";
  for (int k = 0; k < 6; ++k)
    for (const char* norm : {"induced", "entrywise"})
      instances += std::string(R"(, {"theorem": "prop1.chain", "params": {"order": "o", "norm": ")") + norm +
                   R"("}, "verdict": "holds", "lhs": {"lo": "0", "hi": "0"}, "rhs": {"lo": ")" +
                   (k == 3 && norm == std::string("induced") ? rhs_min : std::string(norm) == "entrywise" ? "1/100" : "10") + R"(", "hi": ")" +
                   (k == 3 && norm == std::string("induced") ? rhs_min : std::string(norm) == "entrywise" ? "1/100" : "10") + R"("}})";
  return R"({"input": {"sha256": ")" + sha + R"("}, "counts": {"holds": 13, "violated": )" + std::to_string(violated) +
         R"(, "undecided": 0}, "counts_by_scope": {"pair": {"holds": 13, "violated": )" + std::to_string(violated) +
         R"(, "undecided": 0}}, "instances": [)" + instances + "]}";
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace

TEST_CASE("campaign summary: tightness, median and extremes from hand-made task summaries", "[campaign]") {
  test::TempDir dir("campaign-summary");
  const ttql::CampaignSpec spec = ttql::read_campaign_spec(
      R"({"format": "ttql-campaign/1", "name": "s", "generate": {"states": [3], "actions": [1], "differ": ["r"], "seed": "1..5"}})", ".");
  REQUIRE(spec.tasks.size() == 5);
  // Tightness hi(Delta) / min lo(rhs): 1/2, 1/4 (Delta enclosed: [1/5, 1/4] over rhs 1), 3/4,
  // none (rhs 0), 1. Sorted 1/4, 1/2, 3/4, 1: the lower median is 1/2.
  write(dir / "tasks" / spec.tasks[0].id / "summary.json", task_summary("a", "1", "1", "2", 0));
  write(dir / "tasks" / spec.tasks[1].id / "summary.json", task_summary("b", "1/5", "1/4", "1", 0));
  write(dir / "tasks" / spec.tasks[2].id / "summary.json", task_summary("c", "3/2", "3/2", "2", 1));
  write(dir / "tasks" / spec.tasks[3].id / "summary.json", task_summary("d", "0", "0", "0", 0));
  write(dir / "tasks" / spec.tasks[4].id / "summary.json", task_summary("e", "2", "2", "2", 0));
  const std::string text = ttql::campaign_summary_text(spec, dir);
  const ttql::JsonValue s = ttql::read_json_strict(text);
  const ttql::JsonValue& cell = s.find("cells")->items.at(0);
  CHECK(cell.find("tasks")->text == "5");
  CHECK(cell.find("pairs")->find("holds")->text == "4");
  CHECK(cell.find("pairs")->find("violated")->text == "1");
  CHECK(cell.find("counts")->find("holds")->text == "65");
  CHECK(cell.find("results")->find("prop1.chain")->find("holds")->text == "60");
  const ttql::JsonValue& t = *cell.find("prop1_tightness");
  CHECK(t.find("pairs")->text == "4");
  CHECK(t.find("min")->find("task")->text == spec.tasks[1].id);
  CHECK(t.find("min")->find("lo")->text == "1/5");
  CHECK(t.find("min")->find("hi")->text == "1/4");
  CHECK(t.find("median")->find("task")->text == spec.tasks[0].id);
  CHECK(t.find("median")->find("hi")->text == "1/2");
  CHECK(t.find("max")->find("task")->text == spec.tasks[4].id);
  CHECK(t.find("max")->find("hi")->text == "1");
  const ttql::JsonValue& x = *s.find("extremes");
  CHECK(x.find("tightest")->find("task")->text == spec.tasks[4].id);
  CHECK(x.find("loosest")->find("task")->text == spec.tasks[1].id);
  REQUIRE(x.find("violated")->items.size() == 1);
  CHECK(x.find("violated")->items[0].text == spec.tasks[2].id);
}

TEST_CASE("campaign task: done only when its directory verifies against its manifest", "[campaign]") {
  test::TempDir dir("campaign-done");
  const std::string summary = R"({"input": {"sha256": "abc"}})", cert = "{}\n";
  auto make = [&](const std::string& manifest_extra) {
    std::filesystem::remove_all(dir / "t");
    write(dir / "t" / "summary.json", summary);
    write(dir / "t" / "delta.json", cert);
    write(dir / "t" / "ttql-manifest.json", R"({"format": "ttql-manifest/1", "tool": "ttql-certify 0.1.0", "files": {"delta.json": ")" +
                                                 ttql::sha256_hex(cert) + R"(", "summary.json": ")" + ttql::sha256_hex(summary) + "\"}" +
                                                 manifest_extra + ", \"program\": \"ttql-certify\"}");
  };
  make("");
  CHECK(ttql::task_directory_done(dir / "t", "abc"));
  CHECK_FALSE(ttql::task_directory_done(dir / "t", "abd"));  // another pair's
  write(dir / "t" / "extra.json", "{}");
  CHECK_FALSE(ttql::task_directory_done(dir / "t", "abc"));  // a file the manifest does not list
  make("");
  write(dir / "t" / "delta.json", "{} \n");
  CHECK_FALSE(ttql::task_directory_done(dir / "t", "abc"));  // a file changed since
  make("");
  std::filesystem::remove(dir / "t" / "delta.json");
  CHECK_FALSE(ttql::task_directory_done(dir / "t", "abc"));  // a listed file missing
  make(R"(, "pending": {})");
  CHECK_FALSE(ttql::task_directory_done(dir / "t", "abc"));  // a write under way
  CHECK_FALSE(ttql::task_directory_done(dir / "missing", "abc"));
}
