#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/file_size_limit.h"
#include "core/image.h"
#include "core/temp_dir.h"

namespace vsl {
namespace {

using test::read_bytes;
using test::TempDir;
using test::write_bytes;

TEST(AtomicFile, CommitReplacesTargetAndTempIsHiddenSibling) {
  TempDir dir;
  const std::string target = dir / "out.bin";
  write_bytes(target, "old");
  {
    AtomicFile f(target);
    const std::filesystem::path temp(f.temp_path());
    EXPECT_EQ(temp.parent_path(), dir.path);
    EXPECT_EQ(temp.filename().string().rfind(".out.bin.tmp-", 0), 0u) << f.temp_path();
    EXPECT_TRUE(std::filesystem::exists(temp));
    ASSERT_TRUE(f.write("new", 3));
    EXPECT_EQ(read_bytes(target), "old");  // nothing visible before commit
    f.commit();
    EXPECT_FALSE(std::filesystem::exists(temp));
  }
  EXPECT_EQ(read_bytes(target), "new");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.bin"});
}

TEST(AtomicFile, DestructorWithoutCommitLeavesTargetAndNoTemp) {
  TempDir dir;
  const std::string target = dir / "out.bin";
  write_bytes(target, "old");
  {
    AtomicFile f(target);
    ASSERT_TRUE(f.write("partial", 7));
  }
  EXPECT_EQ(read_bytes(target), "old");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.bin"});
}

TEST(AtomicFile, AbandonedWriteFailsCommitAndKeepsTarget) {
  TempDir dir;
  const std::string target = dir / "out.bin";
  write_bytes(target, "old");
  {
    AtomicFile f(target);
    f.write("x", 1);
    f.abandon("encoder failed");
    EXPECT_FALSE(f.ok());
    try {
      f.commit();
      FAIL() << "commit succeeded";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), target + ": cannot write: encoder failed");
    }
  }
  EXPECT_EQ(read_bytes(target), "old");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.bin"});
}

TEST(AtomicFile, WriteErrorIsStickyAndReportedByCommit) {
  TempDir dir;
  const std::string target = dir / "out.bin";
  write_bytes(target, "old");
  {
    AtomicFile f(target);
    const std::string big(1 << 16, 'x');
    {
      test::FileSizeLimit limit(1024);
      // stdio buffers; the failure shows at some write or at the flush.
      for (int i = 0; i < 4 && f.ok(); ++i) f.write(big.data(), big.size());
      EXPECT_THROW(f.commit(), Error);
    }
  }
  EXPECT_EQ(read_bytes(target), "old");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.bin"});
}

TEST(AtomicFile, RefusesDirectoriesAndMissingDirectories) {
  TempDir dir;
  try {
    AtomicFile f(dir.path.string());
    FAIL() << "opened a directory";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), dir.path.string() + ": cannot write: is a directory");
  }
  const std::string missing = dir / "no-such-dir/out.exr";
  try {
    AtomicFile f(missing);
    FAIL() << "opened in a missing directory";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot write: No such file or directory");
  }
}

TEST(CheckWritable, AcceptsNewAndExistingFilesLeavingNoTrace) {
  TempDir dir;
  EXPECT_NO_THROW(check_writable(dir / "new.exr"));
  EXPECT_TRUE(dir.entries().empty());
  write_bytes(dir / "old.exr", "keep");
  EXPECT_NO_THROW(check_writable(dir / "old.exr"));
  EXPECT_EQ(read_bytes(dir / "old.exr"), "keep");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"old.exr"});
}

TEST(CheckWritable, RejectsDirectoryMissingDirectoryAndDevices) {
  TempDir dir;
  const auto message = [](const std::string& path) {
    try {
      check_writable(path);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string d = dir.path.string();
  EXPECT_EQ(message(d), "cannot write '" + d + "': is a directory");
  EXPECT_EQ(message(d + "/"), "cannot write '" + d + "/': is a directory");
  EXPECT_EQ(message(d + "/missing/"), "cannot write '" + d + "/missing/': not a file name");
  EXPECT_EQ(message(d + "/missing/out.png"),
            "cannot write '" + d + "/missing/out.png': No such file or directory");
  // Renaming over a device node would replace it.
  EXPECT_EQ(message("/dev/null"), "cannot write '/dev/null': not a regular file");
}

}  // namespace
}  // namespace vsl
