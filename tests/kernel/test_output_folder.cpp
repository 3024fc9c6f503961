// The output folder policy (OutputFolder) and checked writes, in-process.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "crackle/error.hpp"
#include "crackle/runner.hpp"

using namespace crackle;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(CRACKLE_BINARY_DIR) / "tests" / "output_folder" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void touch(const fs::path& p, const std::string& text = "x\n") { std::ofstream(p) << text; }

}  // namespace

TEST_CASE("a checked write names the file and the reason: /dev/full is a full disk") {
  try {
    writeFileChecked("/dev/full", std::string(100000, 'x'));
    FAIL("a write to /dev/full succeeded");
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    CHECK(msg.find("/dev/full: cannot write") != std::string::npos);
    CHECK(msg.find("No space left on device") != std::string::npos);
  }
  // A small write fits in the buffer and fails only at the flush: still an error.
  CHECK_THROWS_AS(writeFileChecked("/dev/full", "{}\n"), std::runtime_error);
}

TEST_CASE("an output folder is written aside and replaces an earlier one wholly at commit") {
  const fs::path root = scratch("replace");
  const fs::path out = root / "run";
  fs::create_directories(out);
  touch(out / "summary.json");
  touch(out / "events.csv");
  {
    OutputFolder folder(out.string());
    CHECK(folder.path() == out.string() + ".partial");
    CHECK(fs::is_directory(folder.path()));
    touch(fs::path(folder.path()) / "results.h5");
    CHECK(fs::exists(out / "events.csv"));  // untouched until commit
    folder.commit();
  }
  CHECK(fs::exists(out / "results.h5"));
  CHECK_FALSE(fs::exists(out / "events.csv"));
  CHECK_FALSE(fs::exists(out / "summary.json"));
  CHECK_FALSE(fs::exists(out / ".crackle-partial"));
  for (const auto& entry : fs::directory_iterator(root))  // no staging or replaced folder left
    CHECK(entry.path().filename() == "run");
}

TEST_CASE("an output folder that is not committed is removed, or kept when asked") {
  const fs::path root = scratch("abandon");
  const fs::path out = root / "run";
  {
    OutputFolder folder(out.string());
    touch(fs::path(folder.path()) / "events.csv");
  }
  CHECK_FALSE(fs::exists(root / "run.partial"));
  CHECK_FALSE(fs::exists(out));
  {
    OutputFolder folder(out.string());
    touch(fs::path(folder.path()) / "events.csv");
    folder.keep();
  }
  CHECK(fs::exists(root / "run.partial" / "events.csv"));
  CHECK_FALSE(fs::exists(out));
  {
    OutputFolder folder(out.string());  // what the stopped one left is removed
    CHECK_FALSE(fs::exists(fs::path(folder.path()) / "events.csv"));
    folder.commit();
  }
  CHECK(fs::is_directory(out));
}

TEST_CASE("an output folder that crackle did not write is refused, and left alone") {
  const fs::path root = scratch("refuse");
  fs::create_directories(root / "mine");
  touch(root / "mine" / "data.txt");
  CHECK_THROWS_AS(OutputFolder((root / "mine").string()), InputError);
  CHECK(fs::exists(root / "mine" / "data.txt"));
  CHECK_FALSE(fs::exists(root / "mine.partial"));
  touch(root / "scene.yaml");
  fs::create_directories(root / "sweep");
  touch(root / "sweep" / "sweep.csv");
  touch(root / "sweep" / "scene.yaml");
  CHECK_THROWS_AS(OutputFolder((root / "sweep").string(), {(root / "sweep" / "scene.yaml").string()}), InputError);
  CHECK_NOTHROW(OutputFolder((root / "sweep").string(), {(root / "scene.yaml").string()}));
}

TEST_CASE("a folder that changed into someone else's while the command ran is not replaced at commit") {
  const fs::path root = scratch("changed");
  const fs::path out = root / "run";
  OutputFolder folder(out.string());
  fs::create_directories(out);
  touch(out / "data.txt");
  CHECK_THROWS_AS(folder.commit(), InputError);
  CHECK(fs::exists(out / "data.txt"));
  CHECK(fs::is_directory(folder.path()));  // kept: the results stay where they are
}
