#include "rrsim/export/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace rrsim {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(AtomicFile, ReplacesContentsAndLeavesNoTemporary) {
  const fs::path folder = fs::temp_directory_path() / "rrsim_atomic_test";
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path file = folder / "out.json";
  write_file_atomically(file, "first");
  write_file_atomically(file, "second, longer");
  EXPECT_EQ(read(file), "second, longer");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
  fs::remove_all(folder);
}

TEST(AtomicFile, MissingFolderThrowsAndKeepsNothing) {
  const fs::path file = fs::temp_directory_path() / "rrsim_no_such_folder" / "out.json";
  EXPECT_THROW(write_file_atomically(file, "x"), std::runtime_error);
  EXPECT_FALSE(fs::exists(file));
}

TEST(AtomicFile, FailedWriteKeepsTheOldFile) {
  const fs::path folder = fs::temp_directory_path() / "rrsim_atomic_keep";
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path file = folder / "out.json";
  write_file_atomically(file, "good");
  // The target is a directory now: the rename must fail and the good file elsewhere stays.
  const fs::path blocked = folder / "blocked";
  fs::create_directories(blocked / "inner");
  EXPECT_THROW(write_file_atomically(blocked, "bad"), std::runtime_error);
  EXPECT_EQ(read(file), "good");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 2);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace rrsim
