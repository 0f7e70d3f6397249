#pragma once
// Writing output files so that a crash, a full disk or Ctrl+C never leaves a partial file behind.

#include <string>

namespace fg {

/// A file written in pieces that appears at `path` only once complete: the pieces go to a
/// temporary file in the same folder, flushed to disk and renamed over `path` by commit().
/// Destroyed uncommitted (an error, an exception), it removes the temporary file. A target
/// that exists and is not a regular file (/dev/null, /dev/full, a pipe) is written directly.
/// Every failure throws std::runtime_error naming the path and the reason. While it exists its
/// temporary file is listed for remove_pending_temporaries(), which a signal handler calls.
class AtomicFileWriter {
 public:
  /// Creates the temporary file (or opens the special file) at once, so a bad folder fails
  /// before any work is done.
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /// Writes `data` now (nothing is kept in memory).
  void append(const std::string& data);
  /// Flushes to disk and puts the file in place; the writer is finished afterwards.
  void commit();

 private:
  [[noreturn]] void fail(const std::string& what);
  void drop_temporary();
  std::string path_;
  std::string tmp_;  // empty when writing directly to a special file
  int fd_ = -1;
  int slot_ = -1;  // this writer's entry in the list of pending temporaries, or -1
};

/// Writes `content` to `path` through an AtomicFileWriter.
void write_file_atomically(const std::string& path, const std::string& content);

/// Removes the temporary file of every AtomicFileWriter not yet committed or destroyed, in any
/// thread; async-signal-safe, for a handler that ends the process (see engine/interrupt.h).
void remove_pending_temporaries() noexcept;

/// Number of temporary files currently listed for remove_pending_temporaries() (for tests).
int pending_temporary_count() noexcept;

}  // namespace fg
