#include "skidpad/render/frame_writer.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "render_support.hpp"
#include "skidpad/render/png_io.hpp"
#include "skidpad/render/video.hpp"

namespace skidpad {
namespace {

namespace fs = std::filesystem;
using test::FileSizeLimit;
using test::ScratchDir;

std::vector<fs::path> files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename());
  std::sort(out.begin(), out.end());
  return out;
}

// Sets PATH for the scope of the object.
class PathValue {
 public:
  explicit PathValue(const char* value) {
    if (const char* old = std::getenv("PATH")) old_ = old;
    setenv("PATH", value, 1);
  }
  ~PathValue() { setenv("PATH", old_.c_str(), 1); }
  PathValue(const PathValue&) = delete;
  PathValue& operator=(const PathValue&) = delete;

 private:
  std::string old_;
};

TEST(FrameWriter, WritesNumberedFramesThatDecodeToWhatWasPushed) {
  const ScratchDir dir;
  std::ostringstream log;
  FrameWriter writer(dir.path() / "out", 32, 24, 10.0, false, log);
  std::vector<Image> sent;
  Image frame;
  for (int k = 0; k < 12; ++k) {
    frame = test::noise_image(32, 24, 100u + k, 0x3f);
    sent.push_back(frame);
    writer.push(frame);
  }
  writer.finish();
  EXPECT_EQ(writer.written(), 12u);
  EXPECT_EQ(log.str(), "");
  const auto names = files(dir.path() / "out");
  ASSERT_EQ(names.size(), 12u);
  EXPECT_EQ(names.front(), "frame_00000.png");
  EXPECT_EQ(names.back(), "frame_00011.png");
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(read_png(dir.path() / "out" / names[k]).rgb, sent[k].rgb) << k;
  }
}

// The nice value of each of this process's threads (field 19 of /proc/self/task/*/stat).
std::multiset<int> thread_nice_values() {
  std::multiset<int> out;
  for (const auto& task : fs::directory_iterator("/proc/self/task")) {
    std::ifstream in(task.path() / "stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::istringstream fields(stat.substr(stat.rfind(')') + 2));  // after "pid (comm) "
    std::string field;
    for (int i = 3; i <= 19 && fields >> field; ++i) {
    }
    out.insert(std::stoi(field));
  }
  return out;
}

TEST(FrameWriter, WritesAtALowerPriorityThanTheRenderer) {
  const ScratchDir dir;
  const int own = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
  const int lower = std::min(19, own + FrameWriter::writer_nice);
  const std::multiset<int> before = thread_nice_values();
  std::ostringstream log;
  FrameWriter writer(dir.path(), 8, 6, 30.0, false, log);
  Image frame;
  frame.resize(8, 6);
  writer.push(frame);
  while (writer.written() < 1) std::this_thread::yield();  // the thread is at work
  const std::multiset<int> during = thread_nice_values();
  EXPECT_EQ(during.count(lower), before.count(lower) + 1);
  EXPECT_EQ(getpriority(PRIO_PROCESS, static_cast<id_t>(gettid())), own)
      << "the calling thread keeps its priority";
  writer.finish();
}

TEST(FrameWriter, ReplacesWhatAnEarlierRenderLeft) {
  const ScratchDir dir;
  for (const char* name : {"frame_00007.png", "frame_00001.png.tmp", "tracking.mp4"}) {
    std::ofstream(dir.path() / name) << "old";
  }
  std::ofstream(dir.path() / "notes.txt") << "not ours";
  std::ofstream(dir.path() / "frame_final.png") << "not ours";
  std::ostringstream log;
  FrameWriter writer(dir.path(), 32, 24, 10.0, false, log);
  Image frame = test::noise_image(32, 24, 1, 0x3f);
  writer.push(frame);
  writer.finish();
  EXPECT_EQ(files(dir.path()),
            (std::vector<fs::path>{"frame_00000.png", "frame_final.png", "notes.txt"}));
}

TEST(FrameWriter, RecyclesAFewBuffersHoweverManyFrames) {
  const ScratchDir dir;
  std::ostringstream log;
  FrameWriter writer(dir.path(), 64, 48, 30.0, false, log);
  std::set<const unsigned char*> buffers;
  Image frame;
  for (int k = 0; k < 200; ++k) {
    frame.resize(64, 48);  // what a renderer does to the image it is given
    frame.rgb[0] = static_cast<unsigned char>(k);
    buffers.insert(frame.rgb.data());
    writer.push(frame);
  }
  writer.finish();
  EXPECT_EQ(writer.written(), 200u);
  // The queue, the one being written, the caller's, and the spares between them.
  EXPECT_LE(buffers.size(), FrameWriter::queue_capacity + 3);
}

TEST(FrameWriter, MissingFfmpegIsSaidOnceAndThePngsKept) {
  const ScratchDir dir;
  const PathValue empty("");
  std::ostringstream log;
  FrameWriter writer(dir.path(), 32, 24, 10.0, true, log);
  Image frame;
  for (int k = 0; k < 3; ++k) {
    frame = test::noise_image(32, 24, k, 0x3f);
    writer.push(frame);
  }
  writer.finish();
  EXPECT_FALSE(writer.video());
  EXPECT_EQ(log.str(), "skidpad: ffmpeg is not on PATH: no tracking.mp4, keeping the PNG "
                       "frames in " + dir.path().string() + "\n");
  EXPECT_EQ(files(dir.path()).size(), 3u);
}

TEST(FrameWriter, WritesTheVideoWhenFfmpegIsThere) {
  if (!find_on_path("ffmpeg", std::getenv("PATH"))) GTEST_SKIP() << "ffmpeg is not on PATH";
  const ScratchDir dir;
  std::ostringstream log;
  FrameWriter writer(dir.path(), 64, 48, 10.0, true, log);
  ASSERT_TRUE(writer.video());
  Image frame;
  for (int k = 0; k < 5; ++k) {
    frame = test::noise_image(64, 48, k, 0x3f);
    writer.push(frame);
  }
  writer.finish();
  EXPECT_EQ(log.str(), "");
  EXPECT_GT(fs::file_size(dir.path() / "tracking.mp4"), 0u);
  EXPECT_EQ(files(dir.path()).size(), 6u);  // 5 frames and the video, no temporary
}

TEST(FrameWriter, DirectoryThatCannotBeMadeIsAnError) {
  const ScratchDir dir;
  std::ofstream(dir.path() / "file") << "a file, not a directory";
  std::ostringstream log;
  try {
    FrameWriter writer(dir.path() / "file" / "frames", 32, 24, 10.0, false, log);
    FAIL() << "no error";
  } catch (const RenderWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create directory " +
                                         (dir.path() / "file" / "frames").string()),
              std::string::npos)
        << e.what();
  }
}

TEST(FrameWriter, FullDiskStopsWithAnErrorAndNoHalfFile) {
  const ScratchDir dir;
  std::ostringstream log;
  std::string what;
  {
    // Blank frames fit in the limit, noise (about 9 kB) does not: frame 3 fails.
    const FileSizeLimit limit(4000);
    try {
      FrameWriter writer(dir.path(), 64, 48, 10.0, false, log);
      Image frame;
      for (int k = 0; k < 100; ++k) {
        frame = test::noise_image(64, 48, k, 0x3f);
        if (k < 3) std::fill(frame.rgb.begin(), frame.rgb.end(), 0);
        writer.push(frame);
      }
      writer.finish();
    } catch (const RenderWriteError& e) {
      what = e.what();
    }
  }
  EXPECT_NE(what.find("File too large"), std::string::npos) << what;
  const auto names = files(dir.path());
  EXPECT_EQ(names.size(), 3u);
  for (std::size_t k = 0; k < names.size(); ++k) {
    char expected[32];
    std::snprintf(expected, sizeof expected, "frame_%05zu.png", k);
    EXPECT_EQ(names[k], expected);  // consecutive, no temporary left
    EXPECT_NO_THROW(read_png(dir.path() / names[k])) << names[k];
  }
}

}  // namespace
}  // namespace skidpad
