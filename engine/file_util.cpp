#include "engine/file_util.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fg {

namespace {

// The temporary files of live writers, kept where a signal handler can read them without a lock
// or an allocation: fixed slots, each moved between states by compare-and-swap. Only the writer
// that owns a slot frees it, so a slot cannot change hands under a handler that is reading it.
enum SlotState : int {
  kFree,
  kFilling,   // being claimed: the path is incomplete and its file not created yet
  kListed,    // the path names a temporary file that may exist
  kRemoving,  // a handler is removing the file
  kRemoved,   // removed by a handler; the owner frees the slot
};
struct Slot {
  std::atomic<int> state{kFree};
  char path[4096];  // PATH_MAX on Linux
};
static_assert(std::atomic<int>::is_always_lock_free, "signal handlers read the slot states");
constexpr int kSlots = 64;
Slot slots[kSlots];

// Lists `tmp` before its file is created; the slot, or -1 when the path is too long or every
// slot is taken (then only the destructor removes the file).
int list_temporary(const std::string& tmp) {
  if (tmp.size() >= sizeof(Slot::path)) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (slots[i].state.compare_exchange_strong(expected, kFilling)) {
      std::memcpy(slots[i].path, tmp.c_str(), tmp.size() + 1);
      slots[i].state.store(kListed);
      return i;
    }
  }
  return -1;
}

// Frees the slot once its file is gone or renamed. A slot still kRemoving belongs to a handler
// that is about to end the process: it is left alone.
void unlist_temporary(int slot) {
  if (slot < 0) return;
  int expected = kListed;
  if (!slots[slot].state.compare_exchange_strong(expected, kFree) && expected == kRemoved)
    slots[slot].state.store(kFree);
}

}  // namespace

void remove_pending_temporaries() noexcept {
  for (Slot& s : slots) {
    int expected = kListed;
    if (s.state.compare_exchange_strong(expected, kRemoving)) {
      ::unlink(s.path);
      s.state.store(kRemoved);
    }
  }
}

int pending_temporary_count() noexcept {
  int n = 0;
  for (const Slot& s : slots) n += s.state.load() == kListed;
  return n;
}

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // A device or a pipe cannot be renamed over (and must not be: /dev/null stays a device).
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
    return;
  }
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  slot_ = list_temporary(tmp_);
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const std::string why = std::strerror(errno);
    unlist_temporary(slot_);
    throw std::runtime_error(path_ + ": cannot write: " + why);
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ >= 0) {
    ::close(fd_);
    drop_temporary();
  }
}

// Removes the temporary file, then takes it off the list (never the other way round: a signal
// in between would leave it behind).
void AtomicFileWriter::drop_temporary() {
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
  unlist_temporary(slot_);
  slot_ = -1;
}

void AtomicFileWriter::fail(const std::string& what) {
  const std::string why = std::strerror(errno);
  ::close(fd_);
  drop_temporary();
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
    drop_temporary();
    throw std::runtime_error(path_ + ": write failed: " + why);
  }
  fd_ = -1;
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    drop_temporary();
    throw std::runtime_error(path_ + ": cannot replace: " + why);
  }
  unlist_temporary(slot_);
  slot_ = -1;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFileWriter out(path);
  out.append(content);
  out.commit();
}

}  // namespace fg
