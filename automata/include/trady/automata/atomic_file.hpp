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

/// A result directory replaced as a whole. A run writes into a fresh sibling,
/// ".NAME.partial-XXXXXX" (mkdtemp), and commit() puts it in place of NAME, removing what NAME held
/// before: NAME is always one run's complete set, never files of two runs side by side. A lock
/// (flock on ".NAME.lock" beside it) refuses a second writer of the same NAME while the first
/// runs. A run that ends without commit() (an error, an interrupt) leaves NAME untouched and its
/// files in "NAME.incomplete-XXXXXX" (see abandon()), or nothing when it wrote none.
class StagedDirectory {
 public:
  /// @throws std::runtime_error "cannot write <target>: <reason>" (the parent cannot be created,
  /// the target exists and is not a directory, or another process holds the lock).
  explicit StagedDirectory(std::filesystem::path target);
  /// abandon() unless committed.
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /// Where the run writes.
  [[nodiscard]] const std::filesystem::path& path() const { return staging_; }
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }
  /// Puts the staged files in place of the target and releases the lock.
  /// @throws std::runtime_error naming the target and the OS's reason.
  void commit();
  /// Leaves the staged files as "NAME.incomplete-XXXXXX" (removed when empty) and returns that
  /// path (empty when nothing was written). Never throws.
  std::filesystem::path abandon() noexcept;

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  int lock_fd_ = -1;
  bool done_ = false;
};

}  // namespace trady
