#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <filesystem>
#include <system_error>

#include "core/error.h"
#include "core/image.h"

namespace vsl {
namespace {

namespace fs = std::filesystem;

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

// Why `path` cannot be replaced by a new file, or "" if it can as far as its
// own status goes. Renaming over a device node or directory must never happen.
std::string target_problem(const std::string& path) {
  const fs::path p(path);
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) return ec.message();
  if (fs::is_directory(st)) return "is a directory";
  if (fs::exists(st) && !fs::is_regular_file(st)) return "not a regular file";
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..") return "not a file name";
  return "";
}

// Creates the temporary exclusively; returns its descriptor or -errno.
int create_temp(const std::string& path, std::string* temp) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(path);
  const fs::path dir = p.parent_path();
  const std::string base = cat(".", p.filename().string(), ".tmp-", ::getpid(), "-", counter++);
  *temp = dir.empty() ? base : (dir / base).string();
  const int fd = ::open(temp->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  return fd >= 0 ? fd : -errno;
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (const std::string why = target_problem(path_); !why.empty())
    vsl::fail(path_, ": cannot write: ", why);
  const int fd = create_temp(path_, &temp_);
  if (fd < 0) vsl::fail(path_, ": cannot write: ", errno_text(-fd));
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp_.c_str());
    vsl::fail(path_, ": cannot write: ", errno_text(err));
  }
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!committed_) ::unlink(temp_.c_str());
}

bool AtomicFile::write(const void* data, std::size_t size) {
  if (error_ || !file_) return false;
  if (size && std::fwrite(data, 1, size, file_) != size) {
    error_ = errno ? errno : EIO;
    return false;
  }
  pos_ += size;
  return true;
}

bool AtomicFile::seek(std::uint64_t pos) {
  if (error_ || !file_) return false;
  if (::fseeko(file_, off_t(pos), SEEK_SET) != 0) {
    error_ = errno ? errno : EIO;
    return false;
  }
  pos_ = pos;
  return true;
}

std::string AtomicFile::error_text() const {
  if (error_ == 0) return "";
  return error_ == -1 ? reason_ : errno_text(error_);
}

void AtomicFile::abandon(const std::string& reason) {
  if (error_) return;  // keep the first cause
  error_ = -1;
  reason_ = reason;
}

void AtomicFile::commit() {
  if (committed_ || !file_) vsl::fail(path_, ": cannot write: already committed");
  // Close before renaming: the data must be complete on disk when the name
  // appears, or a crash could leave a truncated file under the final name.
  if (!error_ && std::fflush(file_) != 0) error_ = errno;
  if (!error_ && ::fsync(::fileno(file_)) != 0) error_ = errno;
  if (std::fclose(file_) != 0 && !error_) error_ = errno;
  file_ = nullptr;
  if (!error_ && std::rename(temp_.c_str(), path_.c_str()) != 0) error_ = errno;
  if (error_) vsl::fail(path_, ": cannot write: ", error_text());
  committed_ = true;
}

void check_writable(const std::string& path) {
  if (const std::string why = target_problem(path); !why.empty())
    vsl::fail("cannot write '", path, "': ", why);
  std::string probe;
  const int fd = create_temp(path, &probe);
  if (fd < 0) vsl::fail("cannot write '", path, "': ", errno_text(-fd));
  ::close(fd);
  ::unlink(probe.c_str());
}

void write_text_file(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.write(text.data(), text.size());
  f.commit();
}

}  // namespace vsl
