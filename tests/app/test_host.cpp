// The host seam's file, directory, environment, clock and signal functions
// that apps/ reaches only through platform/host.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "host/host.h"

namespace fs = std::filesystem;

namespace {

std::string fresh_dir(const std::string& name) {
  const std::string dir = std::string(NASDQN_TEST_TMP) + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_back(const std::string& path) {
  std::string text;
  REQUIRE(nasdqn_host::read_file(path, &text));
  return text;
}

}  // namespace

TEST_CASE("list_files: regular files only, symlinks followed, errors named") {
  const std::string dir = fresh_dir("host_list");
  std::string error;
  REQUIRE(nasdqn_host::write_file_atomic(dir + "/b.csv", "b", &error));
  REQUIRE(nasdqn_host::write_file_atomic(dir + "/a.json", "a", &error));
  fs::create_directories(dir + "/sub");
  fs::create_symlink("a.json", dir + "/link.json");
  fs::create_symlink("missing", dir + "/broken");
  std::vector<std::string> names;
  REQUIRE(nasdqn_host::list_files(dir, &names, &error));
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"a.json", "b.csv", "link.json"});
  REQUIRE(nasdqn_host::list_files(dir + "/", &names, &error));
  CHECK(names.size() == 3);

  CHECK_FALSE(nasdqn_host::list_files(dir + "/nope", &names, &error));
  CHECK(error.rfind("cannot list " + dir + "/nope: ", 0) == 0);
  CHECK_FALSE(nasdqn_host::list_files(dir + "/b.csv", &names, &error));
}

TEST_CASE("OutputFile: truncate, append, flushed rows visible before close") {
  const std::string dir = fresh_dir("host_output");
  const std::string path = dir + "/rows.csv";
  std::string error;
  {
    nasdqn_host::OutputFile f;
    CHECK_FALSE(f.is_open());
    CHECK_FALSE(f.write("x", &error));
    REQUIRE(f.open(path, nasdqn_host::OutputFile::Mode::kTruncate, &error));
    CHECK(f.print(&error, "%s,%u\n", "head", 1u));
    CHECK(f.flush(&error));
    CHECK(read_back(path) == "head,1\n");
    CHECK(f.write("row\n", &error));
    CHECK(f.close(&error));
    CHECK_FALSE(f.is_open());
    CHECK(f.close(&error));  // closing twice is harmless
  }
  CHECK(read_back(path) == "head,1\nrow\n");
  {
    nasdqn_host::OutputFile f;
    REQUIRE(f.open(path, nasdqn_host::OutputFile::Mode::kAppend, &error));
    CHECK(f.write("more\n", &error));
  }  // the destructor closes and so flushes
  CHECK(read_back(path) == "head,1\nrow\nmore\n");
  {
    nasdqn_host::OutputFile f;
    REQUIRE(f.open(path, nasdqn_host::OutputFile::Mode::kTruncate, &error));
  }
  CHECK(read_back(path).empty());

  nasdqn_host::OutputFile bad;
  CHECK_FALSE(bad.open(dir + "/no-such-dir/x.csv", nasdqn_host::OutputFile::Mode::kAppend, &error));
  CHECK(error.rfind("cannot open " + dir + "/no-such-dir/x.csv: ", 0) == 0);
  CHECK_FALSE(bad.is_open());
  CHECK_FALSE(bad.flush(nullptr));
}

TEST_CASE("get_env: set, empty and unset variables") {
  std::string value = "untouched";
  ::unsetenv("NASDQN_HOST_TEST_VAR");
  CHECK_FALSE(nasdqn_host::get_env("NASDQN_HOST_TEST_VAR", &value));
  CHECK(value == "untouched");
  ::setenv("NASDQN_HOST_TEST_VAR", "", 1);
  CHECK(nasdqn_host::get_env("NASDQN_HOST_TEST_VAR", &value));
  CHECK(value.empty());
  ::setenv("NASDQN_HOST_TEST_VAR", "42", 1);
  CHECK(nasdqn_host::get_env("NASDQN_HOST_TEST_VAR", &value));
  CHECK(value == "42");
  ::unsetenv("NASDQN_HOST_TEST_VAR");
}

TEST_CASE("sleep_milliseconds waits at least that long") {
  const double t0 = nasdqn_host::monotonic_seconds();
  nasdqn_host::sleep_milliseconds(20);
  CHECK(nasdqn_host::monotonic_seconds() - t0 >= 0.019);
}

TEST_CASE("raise_interrupt takes the stop handlers' path") {
  nasdqn_host::install_stop_handlers();
  CHECK_FALSE(nasdqn_host::stop_requested());
  nasdqn_host::raise_interrupt();
  CHECK(nasdqn_host::stop_requested());
}

TEST_CASE("read_file tells a missing file from one that cannot be read") {
  const std::string dir = fresh_dir("host_read");
  std::string text = "stale", error;
  CHECK(nasdqn_host::read_file(dir + "/none", &text, &error) == nasdqn_host::ReadResult::kMissing);
  CHECK(text.empty());
  CHECK(error.rfind("cannot read " + dir + "/none: ", 0) == 0);
  // A directory opens but cannot be read.
  CHECK(nasdqn_host::read_file(dir, &text, &error) == nasdqn_host::ReadResult::kFailed);
  CHECK(error.rfind("read failed on " + dir + ": ", 0) == 0);
  REQUIRE(nasdqn_host::write_file_atomic(dir + "/big", std::string(200000, 'x'), &error));
  CHECK(nasdqn_host::read_file(dir + "/big", &text, &error) == nasdqn_host::ReadResult::kRead);
  CHECK(text.size() == 200000);
}

TEST_CASE("write_file_atomic: unique temporaries, none left behind, stale ones of dead processes removed") {
  const std::string dir = fresh_dir("host_atomic");
  std::string error;
  // A dead process's leftover (a child that has exited and been reaped),
  // this host's; another host's; an unrelated file.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  const std::string dead = "f.json.tmp." + std::string(host) + "." + std::to_string(child) + ".0";
  const std::string elsewhere = "f.json.tmp.some-other-node." + std::to_string(child) + ".0";
  const std::string mine_earlier = "f.json.tmp." + std::string(host) + "." + std::to_string(::getpid()) + ".99";
  for (const std::string& name : {dead, elsewhere, mine_earlier, std::string("g.json.tmp.x.1.0")}) {
    std::ofstream(dir + "/" + name) << "torn";
  }
  REQUIRE(nasdqn_host::write_file_atomic(dir + "/f.json", "{}", &error));
  CHECK(read_back(dir + "/f.json") == "{}");
  CHECK_FALSE(fs::exists(dir + "/" + dead));
  CHECK_FALSE(fs::exists(dir + "/" + mine_earlier));
  CHECK(fs::exists(dir + "/" + elsewhere));       // its owner may be alive on its node
  CHECK(fs::exists(dir + "/g.json.tmp.x.1.0"));  // another file's
  // A live process's temporary stays: this process is alive.
  const std::string live = "f.json.tmp." + std::string(host) + ".1.0";  // pid 1 always exists
  std::ofstream(dir + "/" + live) << "in flight";
  REQUIRE(nasdqn_host::write_file_atomic(dir + "/f.json", "{\"a\": 1}", &error));
  CHECK(fs::exists(dir + "/" + live));

  CHECK_FALSE(nasdqn_host::write_file_atomic(dir + "/no-such/f.json", "x", &error));
  CHECK(error.rfind("cannot create " + dir + "/no-such/f.json.tmp.", 0) == 0);
}

TEST_CASE("create_file_once: the first writer creates, the others find it whole") {
  const std::string dir = fresh_dir("host_once");
  std::string error;
  CHECK(nasdqn_host::create_file_once(dir + "/config.json", "first", &error) == nasdqn_host::CreateResult::kCreated);
  CHECK(nasdqn_host::create_file_once(dir + "/config.json", "second", &error) == nasdqn_host::CreateResult::kExisted);
  CHECK(read_back(dir + "/config.json") == "first");
  std::vector<std::string> names;
  REQUIRE(nasdqn_host::list_files(dir, &names, &error));
  CHECK(names == std::vector<std::string>{"config.json"});
  CHECK(nasdqn_host::create_file_once(dir + "/none/config.json", "x", &error) == nasdqn_host::CreateResult::kFailed);
}

TEST_CASE("FileLock: exclusive while held, free once released") {
  const std::string dir = fresh_dir("host_lock");
  const std::string path = dir + "/run.lock";
  std::string holder, error;
  nasdqn_host::FileLock first, second;
  REQUIRE(first.acquire(path, &holder, &error) == nasdqn_host::FileLock::Result::kLocked);
  CHECK(first.held());
  // flock belongs to the open file, so a second open in the same process
  // conflicts too, as one from another process would.
  CHECK(second.acquire(path, &holder, &error) == nasdqn_host::FileLock::Result::kBusy);
  CHECK(holder == "pid " + std::to_string(::getpid()) + " on " + [] {
          char h[256] = {0};
          ::gethostname(h, sizeof h - 1);
          return std::string(h);
        }());
  CHECK_FALSE(second.held());
  nasdqn_host::FileLock moved = std::move(first);
  CHECK_FALSE(first.held());
  CHECK(moved.held());
  CHECK(second.acquire(path, &holder, &error) == nasdqn_host::FileLock::Result::kBusy);
  moved.release();
  CHECK(second.acquire(path, &holder, &error) == nasdqn_host::FileLock::Result::kLocked);
  nasdqn_host::FileLock bad;
  CHECK(bad.acquire(dir + "/none/x.lock", &holder, &error) == nasdqn_host::FileLock::Result::kFailed);
  CHECK(error.rfind("cannot open lock file " + dir + "/none/x.lock: ", 0) == 0);
}

TEST_CASE("OutputFile::sync writes the pending rows through") {
  const std::string dir = fresh_dir("host_sync");
  std::string error;
  nasdqn_host::OutputFile f;
  REQUIRE(f.open(dir + "/rows.csv", nasdqn_host::OutputFile::Mode::kTruncate, &error));
  CHECK(f.print(&error, "%s\n", std::string(2000, 'y').c_str()));  // longer than print's local buffer
  CHECK(read_back(dir + "/rows.csv").empty());                    // pending until a flush
  CHECK(f.sync(&error));
  CHECK(read_back(dir + "/rows.csv") == std::string(2000, 'y') + "\n");
}
