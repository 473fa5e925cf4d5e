#include "render/video_writer.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "core/error.h"

extern char** environ;

namespace rg {

namespace {

// raw RGB rows bottom up on stdin -> H.264 MP4 at `out`
std::vector<std::string> ffmpeg_args(int width, int height, double fps, const std::string& out) {
  char size[32], rate[32];
  std::snprintf(size, sizeof(size), "%dx%d", width, height);
  std::snprintf(rate, sizeof(rate), "%.6g", fps);
  // clang-format off
  return {"ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
          "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-r", rate, "-i", "-",
          "-vf", "vflip", "-c:v", "libx264", "-preset", "veryfast", "-crf", "20",
          "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", out};
  // clang-format on
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : output_(path), width_(width), height_(height) {
  if (width % 2 != 0 || height % 2 != 0) {
    throw ConfigError("video size " + std::to_string(width) + "x" + std::to_string(height) +
                      ": H.264 (yuv420p) needs an even width and height");
  }
  if (!(fps > 0 && fps <= 240)) {
    throw ConfigError("--fps " + short_number(fps) + ": expected a frame rate in (0, 240]");
  }
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent)) {
    throw ConfigError(path + ": directory " + parent.string() + " does not exist; create it");
  }
  // a dead ffmpeg must surface as a write error, not kill the process
  std::signal(SIGPIPE, SIG_IGN);
  spawn_ffmpeg(ffmpeg_args(width, height, fps, output_.temp_path()));
}

void VideoWriter::spawn_ffmpeg(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("video: pipe() failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  const int rc = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    pid_ = -1;
    throw ConfigError(std::string("video: cannot start ffmpeg (") + std::strerror(rc) +
                      "); install Debian's ffmpeg (scripts/install-deps.sh)");
  }
  pipe_ = fds[1];
}

VideoWriter::~VideoWriter() {
  if (pid_ < 0) return;
  stop();  // then output_ removes the partial file
}

void VideoWriter::write(const unsigned char* rgb) {
  if (pipe_ < 0) throw std::runtime_error("video: write after close");
  std::size_t left = static_cast<std::size_t>(width_) * height_ * 3;
  while (left > 0) {
    const ssize_t n = ::write(pipe_, rgb, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error("video: ffmpeg stopped reading frames (" + output_.path() + ")");
    rgb += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

bool VideoWriter::stop() {
  if (pipe_ >= 0) ::close(pipe_);
  pipe_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void VideoWriter::close() {
  if (pid_ < 0) return;
  if (!stop()) {
    output_.discard();
    throw std::runtime_error("video: ffmpeg failed writing " + output_.path());
  }
  output_.commit();
}

}  // namespace rg
