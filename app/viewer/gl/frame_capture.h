#pragma once
// Getting pixels out: PNG screenshots (glReadPixels before the swap + stb_image_write) and
// videos written at the simulation rate by piping raw RGB frames into ffmpeg.

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace fg::viewer {

/// RGB pixels of the current GL read buffer, bottom row first (GL order).
std::vector<uint8_t> read_framebuffer_rgb(int width, int height);

/// Writes bottom-row-first RGB pixels as a top-row-first PNG; false (and `error`) on failure.
bool write_png(const std::string& path, const std::vector<uint8_t>& rgb, int width, int height,
               std::string* error);

/// True when `program` is an executable file in one of $PATH's folders.
bool program_in_path(const std::string& program);

/// An ffmpeg process that encodes the frames it is given into a video file.
class VideoRecorder {
 public:
  VideoRecorder() = default;
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// Starts ffmpeg for width x height frames shown at `fps`; false and `error` when ffmpeg is
  /// missing or does not start.
  bool open(const std::string& path, int width, int height, double fps, std::string* error);
  /// Appends one bottom-row-first RGB frame; false once ffmpeg has gone away.
  bool write(const std::vector<uint8_t>& rgb);
  /// Finishes the file; returns ffmpeg's exit status (0 = fine).
  int close();
  /// True between open() and close().
  bool is_open() const { return pipe_ != nullptr; }
  /// Frames written so far.
  int64_t frames() const { return frames_; }
  /// The video file being written.
  const std::string& path() const { return path_; }

 private:
  FILE* pipe_ = nullptr;
  size_t frame_bytes_ = 0;
  int64_t frames_ = 0;
  std::string path_;
};

}  // namespace fg::viewer
