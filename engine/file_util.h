#pragma once
// Writing output files so that a crash or a full disk never leaves a partial file behind.

#include <string>

namespace fg {

/// A file written in pieces that appears at `path` only once complete: the pieces go to a
/// temporary file in the same folder, flushed to disk and renamed over `path` by commit().
/// Destroyed uncommitted (an error, an exception), it removes the temporary file. A target
/// that exists and is not a regular file (/dev/null, /dev/full, a pipe) is written directly.
/// Every failure throws std::runtime_error naming the path and the reason.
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
  std::string path_;
  std::string tmp_;  // empty when writing directly to a special file
  int fd_ = -1;
};

/// Writes `content` to `path` through an AtomicFileWriter.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace fg
