#include "trady/automata/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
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

}  // namespace trady
