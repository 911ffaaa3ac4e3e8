#pragma once
// One way to write a result file: beside its final name, then renamed onto it, so a reader sees the
// old file or the whole new one. The temporary's name is made by mkstemp (O_CREAT | O_EXCL, a random
// suffix) in the target's directory, so nothing planted at a predictable name — a file, or a link to
// somewhere else — is ever opened or written through; the rename replaces a link at the final name
// instead of following it.

#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>

namespace trady {

class AtomicFile {
 public:
  /// Creates the target's directory if missing and the temporary in it.
  /// @throws std::runtime_error "cannot write <target>: <reason>".
  explicit AtomicFile(std::filesystem::path target);
  /// Removes the temporary unless published.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&&) = delete;

  /// Where the content goes (kept in memory until write()).
  [[nodiscard]] std::ostream& stream() { return buffer_; }
  /// Writes the content through the temporary's descriptor and closes it (mode 0644).
  /// @throws std::runtime_error naming the target and the OS's reason.
  void write();
  /// Renames the temporary onto the target (write() first, if not done).
  /// @throws std::runtime_error naming the target and the OS's reason.
  void publish();

  [[nodiscard]] const std::filesystem::path& target() const { return target_; }
  [[nodiscard]] const std::filesystem::path& temporary() const { return temporary_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ostringstream buffer_;
  int fd_ = -1;
  bool written_ = false;
  bool published_ = false;
};

/// `text` into `target`, atomically (AtomicFile).
/// @throws std::runtime_error naming the target and the reason.
void write_file_atomically(const std::filesystem::path& target, std::string_view text);

}  // namespace trady
