// The output rule (include/ttql/output/output_dir.hpp, output_file.hpp), tried from outside as a
// careless user and an attacker would: single-file outputs never replace what the tool did not
// write, a link, a device or an input; names that look like the tool's are the user's; a
// manifest cannot make a run delete a directory; concurrent runs serialize; a full disk
// leaves the directory as it was.
#include <fcntl.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <set>

#include "cli_support.hpp"
#include "temp_dir.hpp"
#include "ttql/core/input_error.hpp"
#include "ttql/output/output_dir.hpp"

namespace fs = std::filesystem;
using test::slurp;
using test::write_file;

namespace {

const std::string kHand = std::string(TTQL_SOURCE_DIR) + "/examples/hand-pair.json";
const std::string kTool = TTQL_CERTIFY_BINARY;

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// Every entry of a directory with its content ("<dir>" for a subdirectory).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    out[e.path().filename().string()] = e.is_directory() ? "<dir>" : slurp(e.path());
  return out;
}

bool has_temporary(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.find(".tmp") != std::string::npos || n.rfind(".ttql-staging-", 0) == 0) return true;
  }
  return false;
}

// Two one-state PRISM models, and `import prism` of them to `out`.
struct PrismFiles {
  fs::path dir;
  explicit PrismFiles(const fs::path& d) : dir(d) {
    write_file(dir / "s.tra", "1 1 1\n0 0 0 1\n");
    write_file(dir / "s.srew", "1 1\n0 1\n");
  }
  test::Run import(const fs::path& out, bool force = false) const {
    std::vector<std::string> args{"import", "prism", "--source", (dir / "s.tra").string() + "," + (dir / "s.srew").string(),
                                  "--target", (dir / "s.tra").string() + "," + (dir / "s.srew").string(), "--gamma-source",
                                  "1/2", "--gamma-target", "1/2", "--out", out.string()};
    if (force) args.push_back("--force");
    return test::run(args);
  }
};

void expect_refused(const test::Run& r, const std::string& why) {
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains(why));
}

}  // namespace

TEST_CASE("import --out replaces only with --force, and never a link, a device, a FIFO or an input") {
  const test::TempDir tmp("rule-import");
  const PrismFiles prism(tmp.path());
  const std::string tra = slurp(tmp / "s.tra");
  write_file(tmp / "notes.txt", "mine\n");
  expect_refused(prism.import(tmp / "notes.txt"), "exists and is not an unchanged file of ttql-certify import");
  CHECK(slurp(tmp / "notes.txt") == "mine\n");
  CHECK(prism.import(tmp / "notes.txt", true).code == 0);  // --force: the user asked for it
  CHECK(slurp(tmp / "notes.txt").rfind("{", 0) == 0);

  for (const bool force : {false, true}) {
    expect_refused(prism.import(tmp / "s.tra", force), "is an input of this command");
    fs::create_hard_link(tmp / "s.tra", tmp / "alias.tra");  // another name, the same file
    expect_refused(prism.import(tmp / "alias.tra", force), "is an input of this command");
    fs::remove(tmp / "alias.tra");
    CHECK(slurp(tmp / "s.tra") == tra);
  }
  REQUIRE(::mkfifo((tmp / "fifo").c_str(), 0600) == 0);
  expect_refused(prism.import(tmp / "fifo", true), "a device, FIFO or socket");
  fs::create_symlink(tmp / "notes.txt", tmp / "link");
  expect_refused(prism.import(tmp / "link", true), "a symbolic link");
  fs::create_symlink(tmp / "nowhere", tmp / "dangling");
  expect_refused(prism.import(tmp / "dangling", true), "a symbolic link");
  CHECK_FALSE(fs::exists(tmp / "nowhere"));
  if (::mknod((tmp / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {  // as root: a device node
    expect_refused(prism.import(tmp / "null", true), "a device, FIFO or socket");
    struct stat st {};
    CHECK((::lstat((tmp / "null").c_str(), &st) == 0 && S_ISCHR(st.st_mode)));
  } else {
    WARN("mknod needs root here: the device-node case was not tried");
  }
  expect_refused(prism.import(tmp / "no-such-dir" / "pair.json"), "cannot open the directory");
  CHECK_FALSE(has_temporary(tmp.path()));
}

TEST_CASE("report --out replaces an earlier report, and nothing else without --force, never its own --mdp") {
  const test::TempDir tmp("rule-report");
  const std::string certs = std::string(TTQL_SOURCE_DIR) + "/certs/hand-pair";
  auto report = [&](const fs::path& out, bool force) {
    std::vector<std::string> args{"report", certs, "--mdp", (tmp / "pair.json").string(), "--out", out.string(),
                                  "--checker", TTQL_CHECK_BINARY};
    if (force) args.push_back("--force");
    return test::run(args);
  };
  fs::copy_file(kHand, tmp / "pair.json");
  REQUIRE(report(tmp / "r.html", false).code == 0);
  CHECK(report(tmp / "r.html", false).code == 0);  // an earlier report, unchanged, is the tool's own
  write_file(tmp / "r.html", slurp(tmp / "r.html") + "<!-- my notes -->\n");  // annotated: the user's now
  expect_refused(report(tmp / "r.html", false), "is not an unchanged file of ttql-certify report");
  CHECK_THAT(slurp(tmp / "r.html"), Catch::EndsWith("<!-- my notes -->\n"));
  fs::create_symlink(tmp / "loop", tmp / "loop");
  expect_refused(report(tmp / "loop", true), "a symbolic link");
  expect_refused(report("/dev/stdout", true), "a symbolic link");  // exit 2, not an internal error
  write_file(tmp / "page.html", "<html>mine</html>");
  expect_refused(report(tmp / "page.html", false), "is not an unchanged file of ttql-certify report");
  CHECK(slurp(tmp / "page.html") == "<html>mine</html>");
  expect_refused(report(tmp / "pair.json", true), "is an input of this command");
  CHECK(slurp(tmp / "pair.json") == slurp(kHand));
  fs::create_symlink(tmp / "r.html", tmp / "link.html");
  expect_refused(report(tmp / "link.html", true), "a symbolic link");
  CHECK_FALSE(has_temporary(tmp.path()));
}

TEST_CASE("names that look like the tool's temporary files are the user's, and a manifest cannot make a run delete one") {
  const test::TempDir tmp("rule-reserved");
  const fs::path out = tmp / "out";
  REQUIRE(test::run({kHand, "--out", out.string(), "--no-rates", "-q"}).code == 0);
  write_file(out / ".ttql-manifest.json.tmp", "my notes\n");
  write_file(tmp / "outside.txt", "outside\n");
  fs::create_directories(out / ".ttql-staging-1234");
  write_file(out / ".ttql-staging-1234" / "data.csv", "1,2\n");
  // A marker of another nonce: the directory is still not the staging directory the manifest names.
  write_file(out / ".ttql-staging-1234" / "ttql-staging-marker", "ttql-certify staging directory 11111111111111111111\n");
  expect_refused(test::run({kHand, "--out", out.string(), "--no-rates", "-q"}), "did not write");
  // The manifest edited to call the user's directory the run's staging directory.
  std::string manifest = slurp(out / ttql::kManifestName);
  manifest.insert(manifest.rfind('}'), ", \"staging\": \".ttql-staging-1234\", \"nonce\": \"00000000000000000000\"");
  write_file(out / ttql::kManifestName, manifest);
  for (int run = 0; run < 2; ++run) {
    INFO("run " << run);
    CHECK(test::run({kHand, "--out", out.string(), "--no-rates", "--force", "-q"}).code == 0);
    CHECK(slurp(out / ".ttql-manifest.json.tmp") == "my notes\n");
    CHECK(slurp(out / ".ttql-staging-1234" / "data.csv") == "1,2\n");
  }
  // A link of a reserved-looking name is never written through.
  fs::remove(out / ".ttql-manifest.json.tmp");
  fs::create_symlink(tmp / "outside.txt", out / ".ttql-manifest.json.tmp");
  CHECK(test::run({kHand, "--out", out.string(), "--no-rates", "--force", "-q", "--coq"}).code == 0);
  CHECK(slurp(tmp / "outside.txt") == "outside\n");
}

TEST_CASE("no run into a directory replaces or removes a file of it that is the command's input") {
  const test::TempDir tmp("rule-inputs");
  ttql::OutputRequest first{tmp / "out", false, "test"};
  REQUIRE(ttql::write_output_directory(first, {{"a.json", "{}\n"}}).empty());
  ttql::OutputRequest second{tmp / "out", false, "test"};
  second.inputs.add((tmp / "out" / "a.json").string());
  CHECK_THROWS_WITH(ttql::check_output_directory(second), Catch::Contains("is an input of this command"));
  CHECK_THROWS_WITH(ttql::write_output_directory(second, {{"b.json", "[]\n"}}), Catch::Contains("is an input"));
  CHECK_THROWS_WITH(ttql::write_output_directory(second, {{"a.json", "[]\n"}}), Catch::Contains("is an input"));
  CHECK(slurp(tmp / "out" / "a.json") == "{}\n");
  CHECK_FALSE(fs::exists(tmp / "out" / "b.json"));
}

TEST_CASE("an --out that is a symbolic link, dangling or not, is refused before any work") {
  const test::TempDir tmp("rule-link-out");
  fs::create_directories(tmp / "real");
  fs::create_symlink(tmp / "missing", tmp / "dangling");
  fs::create_symlink(tmp / "real", tmp / "link");
  for (const char* out : {"dangling", "link", "link/"}) {
    const test::Run r = test::run({kHand, "--out", (tmp / out).string(), "--no-rates"});
    expect_refused(r, "is a symbolic link");
    CHECK_THAT(r.err, !Catch::Contains("Q* of"));  // refused before the computation's progress
  }
  CHECK(fs::is_empty(tmp / "real"));
  CHECK_FALSE(fs::exists(tmp / "missing"));
}

TEST_CASE("concurrent runs into one directory serialize: every run succeeds and the directory verifies") {
  const test::TempDir tmp("rule-concurrent");
  const fs::path out = tmp / "out";
  for (int trial = 0; trial < 5; ++trial) {
    INFO("trial " << trial);
    std::string cmd;
    for (int k = 0; k < 4; ++k)
      cmd += kTool + " " + kHand + " --out " + q(out) + " --no-rates -q " + (k % 2 ? "--coq" : "") + " >" +
             q(tmp / ("out" + std::to_string(k))) + " 2>&1 & pids=\"$pids $!\"\n";
    cmd += "s=0; for p in $pids; do wait $p || s=1; done; exit $s";
    write_file(tmp / "runs.sh", cmd);
    CHECK(shell("bash " + q(tmp / "runs.sh")) == 0);
    std::set<std::string> listed;
    const std::string manifest = slurp(out / ttql::kManifestName);
    for (const auto& e : fs::directory_iterator(out)) {
      const std::string n = e.path().filename().string();
      if (n != ttql::kManifestName) CHECK(manifest.find("\"" + n + "\"") != std::string::npos);
    }
    CHECK_FALSE(has_temporary(out));
    CHECK(test::checker_exit(out, kHand) == 0);
  }
}

TEST_CASE("a full disk at any point leaves the directory as it was, or the run completes") {
  const test::TempDir tmp("rule-full");
  const fs::path mnt = tmp / "mnt";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=4m") != 0) {
    WARN("cannot mount a tmpfs here (needs root): the full-disk cases were not tried");
    return;
  }
  struct Unmount {
    fs::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{mnt};
  auto free_bytes = [&] {
    struct statvfs s {};
    ::statvfs(mnt.c_str(), &s);
    return static_cast<long long>(s.f_bavail) * static_cast<long long>(s.f_frsize);
  };
  const fs::path out = mnt / "out";
  const std::string run = kTool + " " + kHand + " --out " + q(out) + " --no-rates -q --coq >/dev/null 2>" + q(tmp / "err");
  const long long empty = free_bytes();
  REQUIRE(shell(kTool + " " + kHand + " --out " + q(out) + " --no-rates -q >/dev/null 2>&1") == 0);
  const long long needed = 2 * (empty - free_bytes()) + 64 * 1024;  // the run's own files, twice over, and some
  const auto before = snapshot(out);
  int completed = 0, refused = 0;
  for (int step = 0; step <= 24; ++step) {
    const long long leave = needed * step / 24;
    INFO("free space left: " << leave << " bytes");
    write_file(mnt / "filler", "");
    REQUIRE(::truncate((mnt / "filler").c_str(), 0) == 0);
    const int fd = ::open((mnt / "filler").c_str(), O_WRONLY);
    REQUIRE(fd >= 0);
    const long long fill = free_bytes() - leave;
    if (fill > 0) CHECK(::posix_fallocate(fd, 0, fill) == 0);
    ::close(fd);
    const int code = shell(run);
    if (code == 0) {
      ++completed;
      CHECK(test::checker_exit(out, kHand) == 0);
      fs::remove(mnt / "filler");
      REQUIRE(shell(kTool + " " + kHand + " --out " + q(out) + " --no-rates -q >/dev/null 2>&1") == 0);  // back to before
    } else {
      ++refused;
      CHECK(code == 2);
      const std::string err = slurp(tmp / "err");
      CHECK_THAT(err, Catch::Contains("No space left on device"));
      CHECK_THAT(err, Catch::Contains("is as it was"));
      CHECK(snapshot(out) == before);
      CHECK_FALSE(has_temporary(out));
    }
    fs::remove(mnt / "filler");
  }
  CHECK(refused > 0);
  CHECK(completed > 0);
  // A single-file output on a full disk: the previous file stays, no temporary file is left.
  const PrismFiles prism(tmp.path());
  REQUIRE(prism.import(mnt / "pair.json").code == 0);
  const std::string pair = slurp(mnt / "pair.json");
  const int fd = ::open((mnt / "filler").c_str(), O_WRONLY | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  CHECK(::posix_fallocate(fd, 0, free_bytes()) == 0);
  ::close(fd);
  expect_refused(prism.import(mnt / "pair.json", true), "No space left on device");
  CHECK(slurp(mnt / "pair.json") == pair);
  CHECK_FALSE(has_temporary(mnt));
  // Directories a refused run created are removed again.
  CHECK(shell(kTool + " " + kHand + " --out " + q(mnt / "a" / "b" / "c") + " --no-rates -q >/dev/null 2>&1") == 2);
  CHECK_FALSE(fs::exists(mnt / "a"));
}

TEST_CASE("a run killed while removing its staging directory, or stalled while a user edits, loses nothing") {
  const test::TempDir tmp("rule-tidy");
  const fs::path out = tmp / "out";
  const std::string run = kTool + " " + kHand + " --out " + q(out) + " --no-rates -q";
  for (const char* at : {"tidied:1", "tidied:2", "tidied:30", "tidied:69"}) {
    INFO(at);
    REQUIRE(shell(run + " --coq >/dev/null 2>&1") == 0);
    CHECK(shell("TTQL_TEST_KILL_AT=" + std::string(at) + " " + run + " >/dev/null 2>&1") != 0);
    CHECK(shell(run + " >/dev/null 2>&1") == 0);  // the next run recognises the leftover and tidies it
    CHECK_FALSE(has_temporary(out));
    CHECK(test::checker_exit(out, kHand) == 0);
  }
  // A user's file replaced while the run waits between staging and moving: the run gives up.
  const fs::path flag = tmp / "stalled";
  const std::string stalled = "TTQL_TEST_STALL_AT=staged:3:" + flag.string() + " " + run + " --coq 2>" + q(tmp / "err");
  std::system(("(" + stalled + "; echo $? > " + q(tmp / "code") + ") &").c_str());
  for (int i = 0; i < 6000 && !fs::exists(flag); ++i) ::usleep(10000);
  REQUIRE(fs::exists(flag));
  write_file(tmp / "mine", "USER EDIT\n");
  fs::rename(tmp / "mine", out / "delta.json");
  fs::remove(flag);
  for (int i = 0; i < 6000 && !fs::exists(tmp / "code"); ++i) ::usleep(10000);
  ::usleep(100000);
  CHECK(slurp(tmp / "code") == "2\n");
  CHECK_THAT(slurp(tmp / "err"), Catch::Contains("changed while"));
  CHECK(slurp(out / "delta.json") == "USER EDIT\n");
  CHECK_FALSE(has_temporary(out));
}

TEST_CASE("a leftover staging directory holding anything a run does not put there is the user's") {
  const test::TempDir tmp("rule-leftover");
  const fs::path out = tmp / "out";
  const std::string run = kTool + " " + kHand + " --out " + q(out) + " --no-rates -q";
  REQUIRE(shell(run + " >/dev/null 2>&1") == 0);
  CHECK(shell("TTQL_TEST_KILL_AT=renamed:5 " + run + " --coq >/dev/null 2>&1") != 0);
  fs::path staging;
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().filename().string().rfind(".ttql-staging-", 0) == 0) staging = e.path();
  REQUIRE(!staging.empty());
  fs::create_directories(staging / "old");
  write_file(staging / "old" / "delta.json", "the user's, under one of the run's names\n");
  expect_refused(test::run({kHand, "--out", out.string(), "--no-rates", "-q"}), "not a staging directory of a run here");
  fs::rename(staging / "old" / "delta.json", tmp / "kept.json");
  write_file(staging / "user-notes.txt", "precious\n");
  expect_refused(test::run({kHand, "--out", out.string(), "--no-rates", "-q"}), "not a staging directory of a run here");
  CHECK(test::run({kHand, "--out", out.string(), "--no-rates", "-q", "--force"}).code == 0);
  CHECK(slurp(staging / "user-notes.txt") == "precious\n");
  // An empty staging directory that the manifest names holds nothing to lose: it is tidied.
  const fs::path out2 = tmp / "out2";
  REQUIRE(test::run({kHand, "--out", out2.string(), "--no-rates", "-q"}).code == 0);
  std::string manifest = slurp(out2 / ttql::kManifestName);
  manifest.insert(manifest.rfind('}'), ", \"staging\": \".ttql-staging-0123456789abcdef\", \"nonce\": \"0123456789abcdef0123\"");
  write_file(out2 / ttql::kManifestName, manifest);
  fs::create_directories(out2 / ".ttql-staging-0123456789abcdef");
  CHECK(test::run({kHand, "--out", out2.string(), "--no-rates", "-q"}).code == 0);
  CHECK_FALSE(fs::exists(out2 / ".ttql-staging-0123456789abcdef"));
}

TEST_CASE("a subcommand never replaces another's directory, odd --out values are refused clearly") {
  const test::TempDir tmp("rule-subcommands");
  const fs::path out = tmp / "out";
  REQUIRE(test::run({kHand, "--out", out.string(), "--no-rates", "-q"}).code == 0);
  const auto before = snapshot(out);
  const test::Run rates = test::run({"rates", "--gamma-beta", "1/2", "--n", "1..3", "--out", out.string(), "-q"});
  expect_refused(rates, "the manifest of a run of ttql-certify,");
  CHECK(snapshot(out) == before);
  std::string manifest = slurp(out / ttql::kManifestName);  // as written before the subcommand was recorded
  manifest.erase(manifest.find(",\n \"program\""), std::string(",\n \"program\": \"ttql-certify\"").size());
  write_file(out / ttql::kManifestName, manifest);
  expect_refused(test::run({"rates", "--gamma-beta", "1/2", "--n", "1..3", "--out", out.string(), "-q", "--force"}),
                 "the manifest of a run of ttql-certify,");
  CHECK(test::run({kHand, "--out", out.string(), "--no-rates", "-q"}).code == 0);  // the main job's own
  write_file(out / ttql::kManifestName, "not json");
  expect_refused(test::run({kHand, "--out", out.string(), "--no-rates", "-q"}), "ttql-manifest.json (not a readable");
  expect_refused(test::run({kHand, "--out", "", "--no-rates"}), "is empty");
  fs::create_directories(tmp / "real" / "sub");
  fs::create_symlink(tmp / "real", tmp / "lnk");
  for (const char* through : {"lnk/.", "lnk/..", "lnk/sub/.."})
    expect_refused(test::run({kHand, "--out", (tmp / through).string(), "--no-rates"}), "goes through the symbolic link");
  const PrismFiles prism(tmp.path());
  // '-' is standard output for one file (test_cli.cpp), and refused for a directory.
  const test::Run to_stdout = prism.import("-");
  CHECK(to_stdout.code == 0);
  CHECK(to_stdout.out.rfind("{", 0) == 0);
  expect_refused(test::run({kHand, "--out", "-", "--no-rates"}), "is '-', standard output, but this command writes a directory");
  CHECK_FALSE(fs::exists("-"));
}
