#pragma once
// Shared by the libFuzzer harnesses of tests/fuzz: every reader takes a path, so an input's
// bytes go to a file in a scratch folder of this process (removed at exit), and the expected
// failure of a reader (its documented exception) is swallowed while anything else propagates.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/asset_error.h"

#ifndef FG_ASSETS_DIR
#error "FG_ASSETS_DIR must name the shipped assets folder"
#endif

namespace fg::fuzz {

/// A folder of this process under $TMPDIR (else /tmp), created on first use, removed at exit.
inline const std::filesystem::path& scratch_dir() {
  struct Dir {
    std::filesystem::path path;
    Dir() {
      const char* tmp = std::getenv("TMPDIR");
      path = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
             ("fingergait-fuzz-" + std::to_string(::getpid()));
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

/// Writes `size` bytes to `relative` (a file name, or a path with folders) inside the scratch
/// folder and returns the file's path.
inline std::string write_file(const std::string& relative, const uint8_t* data, size_t size) {
  const std::filesystem::path path = scratch_dir() / relative;
  std::filesystem::create_directories(path.parent_path());
  // A new file each time: ext4 flushes a file truncated and rewritten when it is closed, which
  // would cost milliseconds per input.
  std::filesystem::remove(path);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // a full /tmp would make every input look like a missing file
  return path.string();
}

/// Writes a string; see write_file above.
inline std::string write_file(const std::string& relative, const std::string& text) {
  return write_file(relative, reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

/// The shipped assets folder of the source tree.
inline std::string shipped_assets() { return FG_ASSETS_DIR; }

/// Runs `read`; an AssetError (the documented failure of every reader) is an expected outcome.
template <class F>
void expect_asset_error_only(F&& read) {
  try {
    read();
  } catch (const AssetError&) {
  }
}

}  // namespace fg::fuzz
