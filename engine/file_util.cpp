#include "engine/file_util.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fg {

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // A device or a pipe cannot be renamed over (and must not be: /dev/null stays a device).
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
    return;
  }
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ >= 0) ::close(fd_);
  if (fd_ >= 0 && !tmp_.empty()) ::unlink(tmp_.c_str());
}

void AtomicFileWriter::fail(const std::string& what) {
  const std::string why = std::strerror(errno);
  ::close(fd_);
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
  fd_ = -1;
  throw std::runtime_error(path_ + ": " + what + ": " + why);
}

void AtomicFileWriter::append(const std::string& data) {
  if (fd_ < 0) throw std::logic_error(path_ + ": append after commit");
  size_t written = 0;
  while (written < data.size()) {
    const ssize_t n = ::write(fd_, data.data() + written, data.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    written += static_cast<size_t>(n);
  }
}

void AtomicFileWriter::commit() {
  if (fd_ < 0) throw std::logic_error(path_ + ": committed twice");
  if (tmp_.empty()) {
    if (::close(fd_) != 0) {
      fd_ = -1;
      throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
    }
    fd_ = -1;
    return;
  }
  if (::fsync(fd_) != 0) fail("write failed");
  if (::close(fd_) != 0) {
    fd_ = -1;
    const std::string why = std::strerror(errno);
    ::unlink(tmp_.c_str());
    throw std::runtime_error(path_ + ": write failed: " + why);
  }
  fd_ = -1;
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp_.c_str());
    throw std::runtime_error(path_ + ": cannot replace: " + why);
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFileWriter out(path);
  out.append(content);
  out.commit();
}

}  // namespace fg
