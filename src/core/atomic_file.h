// A file written under a temporary name next to its target and renamed over
// it only by commit(), so readers see either the old file or the complete new
// one. rename() is atomic only within one file system, hence the same directory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace vsl {

class AtomicFile {
 public:
  // Creates "<dir>/.<name>.tmp-<pid>-<n>" exclusively; throws vsl::Error
  // "<path>: cannot write: <reason>" (missing directory, path is a directory...).
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // closes and unlinks the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }

  // Buffered writes. They never throw (callers include C callbacks): the first
  // failure is remembered and reported by commit().
  bool write(const void* data, std::size_t size);
  bool seek(std::uint64_t pos);
  std::uint64_t tell() const { return pos_; }
  bool ok() const { return error_ == 0; }
  std::string error_text() const;  // the first failure, or "" if ok()

  // Flushes, syncs and closes the temporary, then renames it over path.
  // Throws vsl::Error on any earlier or present failure (the target is untouched).
  void commit();
  // Abandons the write with a reason; commit() will throw it.
  void abandon(const std::string& reason);

 private:
  std::string path_;
  std::string temp_;
  std::FILE* file_ = nullptr;
  std::uint64_t pos_ = 0;
  int error_ = 0;       // errno of the first failure, or -1 for abandon()
  std::string reason_;  // for error_ == -1
  bool committed_ = false;
};

// Writes `text` to `path` through an AtomicFile (throws vsl::Error).
void write_text_file(const std::string& path, const std::string& text);

}  // namespace vsl
