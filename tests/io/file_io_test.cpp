// Whole-file reading and atomic writing: no temporary survives, a failed
// write leaves nothing behind, and errors name the file.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/json_io.hpp"
#include "model/error.hpp"

namespace teamtask {
namespace {

namespace fs = std::filesystem;

// A fresh empty directory per test, removed afterwards.
class FileIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("teamtask_io_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string write_error(const std::string& file, const std::string& content) {
  try {
    io::write_file_atomic(file, content);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_F(FileIoTest, AtomicWriteCreatesThenReplacesLeavingNoTemporary) {
  const std::string file = (dir_ / "out.json").string();
  io::write_file_atomic(file, "first\n");
  EXPECT_EQ(slurp(file), "first\n");
  EXPECT_EQ(entries(), (std::vector<std::string>{"out.json"}));
  const std::string big(1 << 20, 'x');
  io::write_file_atomic(file, big);
  EXPECT_EQ(slurp(file), big);
  io::write_file_atomic(file, "");
  EXPECT_EQ(slurp(file), "");
  EXPECT_EQ(entries(), (std::vector<std::string>{"out.json"}));
  EXPECT_EQ(io::read_file(file), "");
}

TEST_F(FileIoTest, WriteIntoMissingDirectoryThrowsAndLeavesNothing) {
  const std::string file = (dir_ / "no_such_dir" / "out.json").string();
  EXPECT_EQ(write_error(file, "data"), file + ": cannot write: No such file or directory");
  EXPECT_TRUE(entries().empty());
}

TEST_F(FileIoTest, FailedRenameRemovesTheTemporary) {
  // The target is a directory: the temporary is written, the rename fails.
  const fs::path target = dir_ / "taken";
  fs::create_directory(target);
  const std::string msg = write_error(target.string(), "data");
  EXPECT_EQ(msg.rfind(target.string() + ": cannot write: ", 0), 0u) << msg;
  EXPECT_EQ(entries(), (std::vector<std::string>{"taken"}));
  EXPECT_TRUE(fs::is_empty(target));
}

TEST_F(FileIoTest, ReadErrorsNameTheFile) {
  const std::string missing = (dir_ / "missing.json").string();
  try {
    (void)io::read_file(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot read: No such file or directory");
  }
  try {
    (void)io::read_file(dir_.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir_.string() + ": cannot read: Is a directory");
  }
  EXPECT_THROW((void)io::read_problem(missing), InputError);
  EXPECT_THROW((void)io::read_solution(missing), InputError);
}

TEST_F(FileIoTest, WrittenInstanceReadsBack) {
  const Problem p = io::read_problem(std::string(TEAMTASK_TEST_DATA) + "/good/small.json");
  const std::string file = (dir_ / "small.json").string();
  io::write_file_atomic(file, io::problem_to_json(p));
  EXPECT_EQ(io::problem_to_json(io::read_problem(file)), io::problem_to_json(p));
}

}  // namespace
}  // namespace teamtask
