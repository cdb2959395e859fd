#include "skidpad/render/png_io.hpp"

#include <fcntl.h>
#include <libdeflate.h>
#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace skidpad {
namespace {

struct CompressorFree {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

// One compressor a thread and level (the frame writer's, the figure's).
libdeflate_compressor* compressor(int level) {
  thread_local std::unique_ptr<libdeflate_compressor, CompressorFree> c[13];
  if (level < 0 || level > 12) throw std::invalid_argument("render: deflate level outside 0-12");
  if (!c[level]) c[level].reset(libdeflate_alloc_compressor(level));
  if (!c[level]) throw std::runtime_error("render: cannot allocate a deflate compressor");
  return c[level].get();
}

void put_u32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<unsigned char>(v >> shift));
}

// Appends the chunk whose type and data were written from `start` on: its length before,
// its CRC after.
void close_chunk(std::vector<unsigned char>& out, std::size_t start) {
  const auto length = static_cast<std::uint32_t>(out.size() - start - 4);
  for (int i = 0; i < 4; ++i) out[start - 4 + i] = static_cast<unsigned char>(length >> (24 - 8 * i));
  put_u32(out, libdeflate_crc32(0, out.data() + start, out.size() - start));
}

std::size_t open_chunk(std::vector<unsigned char>& out, const char (&type)[5]) {
  put_u32(out, 0);  // the length, filled in by close_chunk
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  return start;
}

std::runtime_error system_error(const std::string& what, const std::filesystem::path& file,
                                int err) {
  return std::runtime_error("render: " + what + " " + file.string() + ": " +
                            std::strerror(err));
}

}  // namespace

void encode_png(const Image& image, std::vector<unsigned char>& out) {
  thread_local std::vector<unsigned char> raw;  // the filtered scanlines: filter byte 0, row
  const std::size_t stride = image.stride();
  raw.resize(static_cast<std::size_t>(image.height) * (stride + 1));
  for (int y = 0; y < image.height; ++y) {
    unsigned char* line = raw.data() + static_cast<std::size_t>(y) * (stride + 1);
    line[0] = 0;
    std::memcpy(line + 1, image.row(y), stride);
  }
  encode_png_scanlines(raw.data(), image.width, image.height, 1, out);
}

void encode_png_scanlines(const unsigned char* scanlines, int width, int height, int level,
                          std::vector<unsigned char>& out) {
  const std::size_t size = static_cast<std::size_t>(height) * (3 * static_cast<std::size_t>(width) + 1);
  libdeflate_compressor* c = compressor(level);
  // Deflated into memory never zeroed: only the pages written are touched (a first touch
  // costs ~4 us a 4 KiB page here, and the bound is the image's size).
  thread_local std::unique_ptr<unsigned char[]> deflated;
  thread_local std::size_t capacity = 0;
  const std::size_t bound = libdeflate_zlib_compress_bound(c, size);
  if (bound > capacity) deflated.reset(new unsigned char[bound]), capacity = bound;
  const std::size_t n = libdeflate_zlib_compress(c, scanlines, size, deflated.get(), bound);
  if (n == 0) throw std::runtime_error("render: PNG encoding failed: deflate output too large");

  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  out.assign(signature, signature + 8);
  std::size_t start = open_chunk(out, "IHDR");
  put_u32(out, static_cast<std::uint32_t>(width));
  put_u32(out, static_cast<std::uint32_t>(height));
  out.insert(out.end(), {8, 2, 0, 0, 0});  // 8-bit RGB, deflate, adaptive filters, no interlace
  close_chunk(out, start);
  start = open_chunk(out, "IDAT");
  out.insert(out.end(), deflated.get(), deflated.get() + n);
  close_chunk(out, start);
  start = open_chunk(out, "IEND");
  close_chunk(out, start);
}

Image read_png(const std::filesystem::path& file) {
  png_image header;
  std::memset(&header, 0, sizeof header);
  header.version = PNG_IMAGE_VERSION;
  const std::string name = file.string();
  if (!png_image_begin_read_from_file(&header, name.c_str())) {
    throw std::runtime_error("read_png: " + name + ": " + header.message);
  }
  header.format = PNG_FORMAT_RGB;
  Image image;
  image.resize(static_cast<int>(header.width), static_cast<int>(header.height));
  if (!png_image_finish_read(&header, nullptr, image.rgb.data(),
                             static_cast<png_int_32>(image.stride()), nullptr)) {
    throw std::runtime_error("read_png: " + name + ": " + header.message);
  }
  return image;
}

void write_file_atomic(const std::filesystem::path& file, std::span<const unsigned char> bytes) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw system_error("cannot create", tmp, errno);
  std::size_t done = 0;
  int err = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      err = n < 0 ? errno : EIO;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0 && std::rename(tmp.c_str(), file.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    throw system_error("cannot write", file, err);
  }
}

}  // namespace skidpad
