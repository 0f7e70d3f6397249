#include "app/viewer/gl/frame_capture.h"

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <epoxy/gl.h>
#include <stb_image_write.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fg::viewer {

namespace {

// Single-quotes a string for /bin/sh.
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::vector<uint8_t> read_framebuffer_rgb(int width, int height) {
  std::vector<uint8_t> rgb(static_cast<size_t>(width) * height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  return rgb;
}

bool write_png(const std::string& path, const std::vector<uint8_t>& rgb, int width, int height,
               std::string* error) {
  // GL's rows start at the bottom; PNG's at the top.
  const size_t stride = static_cast<size_t>(width) * 3;
  std::vector<uint8_t> flipped(rgb.size());
  for (int y = 0; y < height; ++y) {
    std::memcpy(flipped.data() + y * stride, rgb.data() + (height - 1 - y) * stride, stride);
  }
  if (!stbi_write_png(path.c_str(), width, height, 3, flipped.data(), static_cast<int>(stride))) {
    if (error) *error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

bool program_in_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const std::string f = (dir.empty() ? std::string(".") : dir) + "/" + program;
    if (::access(f.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(f)) return true;
  }
  return false;
}

VideoRecorder::~VideoRecorder() { close(); }

bool VideoRecorder::open(const std::string& path, int width, int height, double fps,
                         std::string* error) {
  if (!program_in_path("ffmpeg")) {
    if (error)
      *error = "--record needs ffmpeg, which is not installed (Debian: apt-get install ffmpeg)";
    return false;
  }
  // Frames arrive bottom row first: vflip. Odd sizes are padded for yuv420p.
  std::ostringstream cmd;
  cmd << "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " << width << "x" << height
      << " -framerate " << fps
      << " -i - -vf 'vflip,pad=ceil(iw/2)*2:ceil(ih/2)*2' -pix_fmt yuv420p " << shell_quote(path);
  // A dead ffmpeg must show up as a failed write, not kill the viewer.
  std::signal(SIGPIPE, SIG_IGN);
  pipe_ = ::popen(cmd.str().c_str(), "w");
  if (!pipe_) {
    if (error) *error = "cannot start ffmpeg: " + std::string(std::strerror(errno));
    return false;
  }
  frame_bytes_ = static_cast<size_t>(width) * height * 3;
  frames_ = 0;
  path_ = path;
  return true;
}

bool VideoRecorder::write(const std::vector<uint8_t>& rgb) {
  if (!pipe_ || rgb.size() != frame_bytes_) return false;
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size()) return false;
  ++frames_;
  return true;
}

int VideoRecorder::close() {
  if (!pipe_) return 0;
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace fg::viewer
