#include "trady/automata/atomic_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

namespace trady {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const fs::path& target, const std::string& reason) {
  throw std::runtime_error("cannot write " + target.string() + ": " + reason);
}

}  // namespace

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  const fs::path parent = target_.parent_path();
  std::error_code ec;
  if (!parent.empty()) {
    fs::create_directories(parent, ec);
    if (ec) fail(target_, "cannot create the directory " + parent.string() + ": " + ec.message());
  }
  // ".<name>.XXXXXX" beside the target: hidden, and on the same file system for the rename.
  std::string pattern = (parent / ("." + target_.filename().string() + ".XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  fd_ = ::mkstemp(name.data());
  if (fd_ < 0) fail(target_, std::string("cannot create a temporary file: ") + std::strerror(errno));
  temporary_ = fs::path(name.data());
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : target_(std::move(other.target_)),
      temporary_(std::move(other.temporary_)),
      buffer_(std::move(other.buffer_)),
      fd_(std::exchange(other.fd_, -1)),
      written_(other.written_),
      published_(std::exchange(other.published_, true)) {}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!published_ && !temporary_.empty()) ::unlink(temporary_.c_str());
}

void AtomicFile::write() {
  if (written_) return;
  const std::string text = std::move(buffer_).str();
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(target_, std::strerror(errno));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fchmod(fd_, 0644) != 0) fail(target_, std::strerror(errno));
  const int closed = ::close(std::exchange(fd_, -1));
  if (closed != 0) fail(target_, std::strerror(errno));
  written_ = true;
}

void AtomicFile::publish() {
  write();
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) fail(target_, std::strerror(errno));
  published_ = true;
}

void write_file_atomically(const fs::path& target, std::string_view text) {
  AtomicFile file(target);
  file.stream() << text;
  file.publish();
}

namespace {

// A fresh directory "<parent>/<prefix>XXXXXX".
fs::path fresh_directory(const fs::path& parent, const std::string& prefix, const fs::path& target) {
  std::string pattern = (parent / (prefix + "XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) fail(target, std::strerror(errno));
  return pattern;
}

}  // namespace

StagedDirectory::StagedDirectory(fs::path target) : target_(std::move(target)) {
  if (target_.filename().empty()) target_ = target_.parent_path();  // "out/" names "out"
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) fail(target_, "cannot create " + parent.string() + ": " + ec.message());
  const auto status = fs::symlink_status(target_, ec);
  if (fs::exists(status) && !fs::is_directory(status)) fail(target_, "it exists and is not a directory");
  const std::string name = target_.filename().string();
  const fs::path lock = parent / ("." + name + ".lock");
  lock_fd_ = ::open(lock.c_str(), O_CREAT | O_RDWR | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (lock_fd_ < 0) fail(target_, "cannot open the lock " + lock.string() + ": " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    fail(target_, "another trady is writing it (" + lock.string() +
                      " is locked); wait for that run to finish or choose another --out");
  }
  staging_ = fresh_directory(parent, "." + name + ".partial-", target_);
}

StagedDirectory::~StagedDirectory() {
  if (!done_) (void)abandon();
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
}

void StagedDirectory::commit() {
  const fs::path parent = staging_.parent_path();
  std::error_code ec;
  fs::path old;
  if (fs::exists(fs::symlink_status(target_, ec))) {
    // The old set moves aside in one rename, the new one takes its name in another.
    old = fresh_directory(parent, "." + target_.filename().string() + ".old-", target_);
    if (::rename(target_.c_str(), old.c_str()) != 0) {
      const std::string reason = std::strerror(errno);
      fs::remove(old, ec);
      fail(target_, "cannot move the previous results aside: " + reason);
    }
  }
  if (::rename(staging_.c_str(), target_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    if (!old.empty()) (void)::rename(old.c_str(), target_.c_str());  // put the previous set back
    fail(target_, reason);
  }
  done_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
  ::close(lock_fd_);  // the run is done: the next writer may start
  lock_fd_ = -1;
}

fs::path StagedDirectory::abandon() noexcept {
  if (done_) return {};
  done_ = true;
  std::error_code ec;
  if (fs::is_empty(staging_, ec) || ec) {
    fs::remove(staging_, ec);
    return {};
  }
  try {
    const fs::path parent = staging_.parent_path();
    const fs::path kept = fresh_directory(parent, target_.filename().string() + ".incomplete-", target_);
    fs::remove(kept, ec);
    if (::rename(staging_.c_str(), kept.c_str()) == 0) return kept;
  } catch (...) {
  }
  return staging_;
}

}  // namespace trady
