// The host seam's file, directory, environment, clock and signal functions
// that apps/ reaches only through platform/host.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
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
