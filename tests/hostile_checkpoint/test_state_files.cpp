// The checkpoint's checksum (64-bit FNV-1a) and the files a plugin appends to, as a restart
// checks them (core/src/state.cpp): a file that is missing or cut short is refused naming it,
// and the handle the plugin holds stays its own to close (closing it twice crashed a restart).
#include <H5Cpp.h>
#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "crackle/checkpoint.hpp"
#include "crackle/error.hpp"
#include "crackle/state.hpp"

namespace fs = std::filesystem;
using namespace crackle;

namespace {

std::string text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write(const fs::path& path, const std::string& s) { std::ofstream(path, std::ios::binary) << s; }

}  // namespace

TEST_CASE("the checksum is 64-bit FNV-1a: the reference vectors, and continued over pieces") {
  // From the FNV authors' test suite (offset basis, "a", "foobar").
  CHECK(fnv1a64("", 0) == 0xcbf29ce484222325ULL);
  CHECK(fnv1a64("a", 1) == 0xaf63dc4c8601ec8cULL);
  CHECK(fnv1a64("foobar", 6) == 0x85944171f73967e8ULL);
  CHECK(fnv1a64("bar", 3, fnv1a64("foo", 3)) == 0x85944171f73967e8ULL);
}

TEST_CASE("a file appended to: saved with its length, lines and checksum; a restart refuses it missing or cut short") {
  const fs::path dir = fs::temp_directory_path() / ("crackle-state-files-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path csv = dir / "events.csv", other = dir / "setup.csv";
  H5::Exception::dontPrint();
  {
    H5::H5File file((dir / "state.h5").string(), H5F_ACC_TRUNC);
    H5::Group g = file.createGroup("/p");
    std::FILE* f = std::fopen(csv.c_str(), "w");
    REQUIRE(f);
    std::fputs("id\n1\n2\n", f);
    StateWriter w(&g, "state.h5 /p");
    w.file("events_csv", f);
    std::fputs("3\n", f);  // after the checkpoint: a restart cuts it off
    std::fclose(f);
    H5::DataSet set = g.openDataSet("events_csv");
    std::int64_t length = 0, lines = 0;
    std::uint64_t hash = 0;
    set.read(&length, H5::PredType::NATIVE_INT64);
    set.openAttribute("lines").read(H5::PredType::NATIVE_INT64, &lines);
    set.openAttribute("prefix_fnv1a64").read(H5::PredType::NATIVE_UINT64, &hash);
    std::string name;
    H5::Attribute a = set.openAttribute("file");
    a.read(a.getStrType(), name);
    CHECK(length == 7);
    CHECK(lines == 3);
    CHECK(hash == fnv1a64("id\n1\n2\n", 7));
    CHECK(name == "events.csv");
  }
  H5::H5File file((dir / "state.h5").string(), H5F_ACC_RDONLY);
  H5::Group g = file.openGroup("/p");
  StateReader r(&g, "state.h5 /p");
  const std::string full = text(csv);

  auto refusedKeepingHandle = [&](const std::string& words) {
    std::FILE* current = std::fopen(other.c_str(), "w");
    REQUIRE(current);
    std::string message;
    try {
      r.file("events_csv", csv.string(), current);
    } catch (const InputError& e) {
      message = e.what();
    }
    CHECK(message.find(csv.string()) != std::string::npos);
    CHECK_MESSAGE(message.find(words) != std::string::npos, message);
    // The handle is still open and the caller's: it writes, and closes once.
    CHECK(std::fputs("header\n", current) >= 0);
    CHECK(std::fclose(current) == 0);
    CHECK(text(other) == "header\n");
  };
  SUBCASE("missing") {
    fs::remove(csv);
    refusedKeepingHandle("is missing");
  }
  SUBCASE("cut to its header") {
    write(csv, "id\n");
    refusedKeepingHandle("holds 3 bytes, fewer than the 7");
  }
  SUBCASE("as the stopped run left it: cut back to the checkpoint and appended to") {
    CHECK(full == "id\n1\n2\n3\n");
    std::FILE* current = std::fopen(other.c_str(), "w");
    std::FILE* f = r.file("events_csv", csv.string(), current);  // closes `current`
    REQUIRE(f);
    std::fputs("3b\n", f);
    std::fclose(f);
    CHECK(text(csv) == "id\n1\n2\n3b\n");
  }
  file.close();
  fs::remove_all(dir);
}
