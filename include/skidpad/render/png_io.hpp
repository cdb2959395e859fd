#pragma once
// PNG encoding (libdeflate), decoding (libpng), and files that never appear half-written.

#include <filesystem>
#include <span>
#include <vector>

#include "skidpad/render/image.hpp"

namespace skidpad {

// Encodes `image` as an 8-bit RGB PNG into `out` (replacing its contents). Tuned for speed:
// no filter, one IDAT chunk deflated by libdeflate at level 1 (on a 720p frame 1.5x faster
// than zlib level 1, the fastest libpng setting, and 25% smaller; libspng would deflate with
// zlib too). Throws std::runtime_error on failure.
void encode_png(const Image& image, std::vector<unsigned char>& out);

// The same from rows already laid out as PNG scanlines (each row a filter-type byte, then
// its 3 * width bytes), deflated at libdeflate's `level` (0-12).
void encode_png_scanlines(const unsigned char* scanlines, int width, int height, int level,
                          std::vector<unsigned char>& out);

// Decodes a PNG file of any colour type to 8-bit RGB (alpha dropped, grey and palette
// expanded). Throws std::runtime_error naming the file if it is missing or not a valid PNG.
Image read_png(const std::filesystem::path& file);

// Writes `bytes` to `<file>.tmp` and renames it to `file`, so a reader never sees a partial
// file under the final name; on failure removes the temporary and throws std::runtime_error
// naming the file and the system's reason (e.g. "No space left on device").
void write_file_atomic(const std::filesystem::path& file, std::span<const unsigned char> bytes);

}  // namespace skidpad
