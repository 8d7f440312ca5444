#include "tarsus/core/file_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "tarsus/core/error.hpp"

namespace tarsus {
namespace {

TEST(FileIo, AtomicWriteThenRead) {
  const auto dir = std::filesystem::temp_directory_path() / "tarsus_file_io_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "x.txt";
  write_file_atomic(path, "hello");
  EXPECT_EQ(read_text_file(path.string()), "hello");
  // No temporary files left behind.
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  EXPECT_EQ(n, 1);
  std::filesystem::remove_all(dir);
}

TEST(FileIo, MissingFolderIsInputError) {
  EXPECT_THROW(write_file_atomic("/nonexistent_dir_xyz/out.txt", "x"), InputError);
  EXPECT_THROW(read_text_file("/nonexistent_dir_xyz/in.txt"), InputError);
}

}  // namespace
}  // namespace tarsus
