// The one reader of input files and writer of output files (whirl/core/Files.hpp, issue 17).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/Files.hpp"

namespace fs = std::filesystem;
using namespace whirl;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("whirl_files_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <class F>
std::string message(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Files, ReadsARegularFileWhole) {
  const fs::path d = fresh("read");
  const std::string text("a = 1\n\0b\r\n", 10);
  std::ofstream(d / "m.toml", std::ios::binary) << text;
  EXPECT_EQ(readInputFile((d / "m.toml").string(), "model file"), text);
  std::ofstream(d / "empty.toml");
  EXPECT_EQ(readInputFile((d / "empty.toml").string(), "model file"), "");
  fs::create_symlink(d / "m.toml", d / "link.toml");  // a link to a regular file is one
  EXPECT_EQ(readInputFile((d / "link.toml").string(), "model file"), text);
}

TEST(Files, RefusesWhatIsNotARegularFileOfBoundedSize) {
  const fs::path d = fresh("refuse");
  EXPECT_EQ(message([&] { readInputFile("/dev/zero", "study file"); }),
            "/dev/zero: cannot read study file: it is a character device, not a regular file");
  EXPECT_EQ(message([&] { readInputFile(d.string(), "deck file"); }),
            d.string() + ": cannot read deck file: it is a directory, not a regular file");
  EXPECT_EQ(message([&] { readInputFile((d / "none").string(), "table file"); }),
            (d / "none").string() + ": cannot open table file: No such file or directory");
  std::ofstream(d / "big");
  fs::resize_file(d / "big", kMaxInputFileBytes + 1);
  EXPECT_EQ(message([&] { readInputFile((d / "big").string(), "time-history file"); }),
            (d / "big").string() + ": cannot read time-history file: it is 67108865 bytes; the limit is 67108864 bytes (64 MiB)");
  fs::resize_file(d / "big", kMaxInputFileBytes);  // the limit itself is allowed
  EXPECT_EQ(readInputFile((d / "big").string(), "time-history file").size(), kMaxInputFileBytes);
}

TEST(Files, WritesAtomicallyAndKeepsTheMode) {
  const fs::path d = fresh("write");
  const std::string p = (d / "r.csv").string();
  writeFileAtomically(p, "one\n");
  EXPECT_EQ(slurp(p), "one\n");
  fs::permissions(p, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  writeFileAtomically(p, "two\n");
  EXPECT_EQ(slurp(p), "two\n");
  EXPECT_EQ(fs::status(p).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(d)) entries += e.exists();
  EXPECT_EQ(entries, 1u);  // no temporary file left
  writeFileAtomically("/dev/null", "into a device: written directly\n");
}

TEST(Files, FailuresNameTheFileAndLeaveItAsItWas) {
  const fs::path d = fresh("fail");
  std::ofstream(d / "file") << "x";
  EXPECT_EQ(message([&] { writeFileAtomically((d / "file" / "r.csv").string(), "a"); }),
            (d / "file" / "r.csv").string() + ": cannot write: cannot create a temporary file in " +
                (d / "file").string() + ": Not a directory");
  fs::create_directories(d / "dir.csv");
  EXPECT_EQ(message([&] { writeFileAtomically((d / "dir.csv").string(), "a"); }),
            (d / "dir.csv").string() + ": cannot write: it is a directory");
  if (fs::exists("/dev/full")) {
    fs::create_symlink("/dev/full", d / "full.json");
    EXPECT_EQ(message([&] { writeFileAtomically((d / "full.json").string(), "{}"); }),
              (d / "full.json").string() + " (-> /dev/full): cannot write: No space left on device");
  }
  EXPECT_EQ(message([&] { createFolder((d / "file" / "sub").string()); }),
            (d / "file" / "sub").string() + ": cannot create the folder: Not a directory");
  EXPECT_NE(message([&] { createFolder((d / "file").string()); }).find((d / "file").string() + ": cannot create the folder: "),
            std::string::npos);
  EXPECT_EQ(slurp(d / "file"), "x");
}
