#include "skidpad/render/frame_writer.hpp"

#include <pthread.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "skidpad/render/png_io.hpp"
#include "skidpad/render/video.hpp"

namespace skidpad {
namespace {

// What an earlier render left in `dir`: frames, the video and their temporaries.
bool earlier_output(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  if (name == "tracking.mp4" || name == "tracking.mp4.tmp") return true;
  std::string_view stem(name);
  if (stem.ends_with(".tmp")) stem.remove_suffix(4);
  if (!stem.starts_with("frame_") || !stem.ends_with(".png")) return false;
  stem = stem.substr(6, stem.size() - 10);
  return !stem.empty() && std::all_of(stem.begin(), stem.end(), [](char c) {
    return c >= '0' && c <= '9';
  });
}

}  // namespace

FrameWriter::FrameWriter(const std::filesystem::path& dir, int width, int height, double fps,
                         bool video, std::ostream& log)
    : dir_(dir), width_(width), height_(height) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_)) {
    throw RenderWriteError("render: cannot create directory " + dir_.string() + ": " +
                           (ec ? ec.message() : "not a directory"));
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
    if (entry.is_regular_file() && earlier_output(entry.path())) {
      std::filesystem::remove(entry.path(), ec);
    }
  }
  if (video) {
    if (const auto ffmpeg = find_on_path("ffmpeg", std::getenv("PATH"))) {
      try {
        video_ = std::make_unique<VideoEncoder>(*ffmpeg, dir_ / "tracking.mp4", width, height,
                                                fps);
      } catch (const std::runtime_error& e) {
        throw RenderWriteError(e.what());
      }
    } else {
      log << "skidpad: ffmpeg is not on PATH: no tracking.mp4, keeping the PNG frames in "
          << dir_.string() << "\n";
    }
  }
  thread_ = std::thread([this] { run(); });
}

FrameWriter::~FrameWriter() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    if (!finished_ && error_.empty()) error_ = "render: stopped";  // drop what is queued
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void FrameWriter::push(Image& frame) {
  std::unique_lock lock(mutex_);
  if (closing_) throw std::logic_error("FrameWriter::push after finish");
  changed_.wait(lock, [&] { return queue_.size() < queue_capacity || !error_.empty(); });
  if (!error_.empty()) throw RenderWriteError(error_);
  queue_.push_back(std::move(frame));
  frame = Image{};
  if (!spare_.empty()) {
    frame = std::move(spare_.back());
    spare_.pop_back();
  }
  lock.unlock();
  changed_.notify_all();
}

void FrameWriter::finish() {
  if (finished_) return;
  finished_ = true;
  {
    std::unique_lock lock(mutex_);
    closing_ = true;
    changed_.notify_all();
  }
  thread_.join();
  if (error_.empty() && video_) {
    try {
      video_->finish();
    } catch (const std::runtime_error& e) {
      error_ = e.what();
    }
  }
  if (!error_.empty()) throw RenderWriteError(error_);
}

std::size_t FrameWriter::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

void FrameWriter::write(std::size_t index, const Image& frame) {
  if (frame.width != width_ || frame.height != height_) {
    throw std::runtime_error("render: frame " + std::to_string(index) + " is " +
                             std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                             ", not " + std::to_string(width_) + "x" + std::to_string(height_));
  }
  encode_png(frame, png_);
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu.png", index);
  write_file_atomic(dir_ / name, png_);
  if (video_) video_->write(frame);
}

void FrameWriter::run() {
  // A write into a dead ffmpeg then fails with EPIPE instead of killing the process.
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, nullptr);
  // On Linux a thread's own nice value (clamped to 19); a failure only leaves it as it was.
  const auto self = static_cast<id_t>(gettid());
  errno = 0;
  const int nice = getpriority(PRIO_PROCESS, self);
  if (errno == 0) setpriority(PRIO_PROCESS, self, nice + writer_nice);

  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (queue_.empty()) return;
    Image frame = std::move(queue_.front());
    queue_.pop_front();
    const std::size_t index = written_;
    const bool failed = !error_.empty();
    lock.unlock();
    std::string error;
    if (!failed) {
      try {
        write(index, frame);
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    lock.lock();
    if (error.empty() && !failed) ++written_;
    if (!error.empty()) error_ = error;
    spare_.push_back(std::move(frame));
    changed_.notify_all();
  }
}

}  // namespace skidpad
