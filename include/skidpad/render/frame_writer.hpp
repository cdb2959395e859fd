#pragma once
// Writes rendered frames off the rendering thread: a bounded queue (memory stays flat for
// any run length) feeding one thread that encodes PNGs, writes each as frame_00000.png,
// frame_00001.png ... through a temporary name, and pipes it to ffmpeg for tracking.mp4.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <ostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "skidpad/render/image.hpp"

namespace skidpad {

class VideoEncoder;

// A frame or the video could not be written (unwritable directory, disk full, ffmpeg
// failed). The CLI reports what() and exits with status 4.
class RenderWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FrameWriter {
 public:
  static constexpr std::size_t queue_capacity = 4;  // frames waiting to be written
  // How far the writing thread's nice value lies above the renderer's: llvmpipe's rasterizing
  // threads, which set the frame rate, take a core first and the PNG encoding fills the time
  // they leave idle (README "Benchmarks"). Beside CPU-bound threads of the same session or
  // cgroup it gets a third of their share.
  static constexpr int writer_nice = 5;

  // Creates `dir` and removes what an earlier render left there (frame_*.png,
  // tracking.mp4 and their temporaries; nothing else). With `video`, looks for ffmpeg on
  // $PATH and pipes the frames into
  // dir/tracking.mp4 at `fps`; without ffmpeg says so once on `log` and keeps the PNGs.
  // Throws RenderWriteError if `dir` cannot be created or ffmpeg cannot be started.
  FrameWriter(const std::filesystem::path& dir, int width, int height, double fps,
              bool video, std::ostream& log);
  ~FrameWriter();  // stops the thread; a video not finished is removed
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues `frame` (width x height) as the next frame and leaves a spare image in its place
  // to render the next one into. Blocks while the queue is full. Throws RenderWriteError
  // once any write has failed.
  void push(Image& frame);
  // Writes everything queued and closes the video. Throws RenderWriteError on a failure.
  void finish();

  std::size_t written() const;  // frames on disk so far
  bool video() const { return video_ != nullptr; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  void run();  // the writing thread
  void write(std::size_t index, const Image& frame);

  std::filesystem::path dir_;
  int width_;
  int height_;
  std::unique_ptr<VideoEncoder> video_;
  std::vector<unsigned char> png_;  // the writing thread's encoding buffer

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Image> queue_;
  std::vector<Image> spare_;  // written frames' buffers, handed back by push
  std::size_t written_ = 0;
  bool closing_ = false;
  std::string error_;  // the first failure; non-empty stops writing
  bool finished_ = false;
  std::thread thread_;
};

}  // namespace skidpad
