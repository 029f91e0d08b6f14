// PNG and JPEG encoding of 8-bit images (gray, BGR, BGRA) through libpng and libjpeg(-turbo).
// OpenCV's own codecs are not linked: Debian's libopencv-imgcodecs pulls in GDAL and about 120
// libraries more, which made every skillbench-cli start (and every cluster task) ~0.1 s slower.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace sb {

enum class ImageFormat { Png, Jpeg };

// Throws RenderError for an image that is not 8-bit with 1, 3 or 4 channels, or when the
// encoder fails. JPEG is written at quality 95 (alpha dropped).
std::vector<std::uint8_t> encodeImage(const cv::Mat& image, ImageFormat format);
// The PNG file's bytes as a string (what a VLM or LLM request carries).
std::string pngBytes(const cv::Mat& image);

}  // namespace sb
