// PNG through libpng's simplified API, JPEG through libjpeg with libjpeg-turbo's BGR input.
#include "core/render/image_codec.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>  // jpeglib.h needs FILE
#include <cstdlib>
#include <string>

#include <jpeglib.h>

#include "core/render/gl_renderer.h"

namespace sb {
namespace {

std::vector<std::uint8_t> encodePng(const cv::Mat& image) {
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(image.cols);
    png.height = static_cast<png_uint_32>(image.rows);
    png.format = image.channels() == 1   ? PNG_FORMAT_GRAY
                 : image.channels() == 3 ? PNG_FORMAT_BGR
                                         : PNG_FORMAT_BGRA;
    const auto stride = static_cast<png_int_32>(image.step[0]);
    png_alloc_size_t size = 0;
    std::vector<std::uint8_t> out;
    if (png_image_write_to_memory(&png, nullptr, &size, 0, image.data, stride, nullptr)) {
        out.resize(size);
        if (png_image_write_to_memory(&png, out.data(), &size, 0, image.data, stride, nullptr)) {
            out.resize(size);
            return out;
        }
    }
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("PNG encoding failed: " + why);
}

struct JpegErrors {
    jpeg_error_mgr manager;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

void jpegFail(j_common_ptr cinfo) {
    auto* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
    (*cinfo->err->format_message)(cinfo, errors->message);
    std::longjmp(errors->jump, 1);
}

// Only plain C objects live between setjmp and longjmp.
bool compressJpeg(const cv::Mat& image, unsigned char** buffer, unsigned long* size,
                  JpegErrors& errors) {
    jpeg_compress_struct c{};
    c.err = jpeg_std_error(&errors.manager);
    errors.manager.error_exit = jpegFail;
    if (setjmp(errors.jump)) {
        jpeg_destroy_compress(&c);
        return false;
    }
    jpeg_create_compress(&c);
    jpeg_mem_dest(&c, buffer, size);
    c.image_width = static_cast<JDIMENSION>(image.cols);
    c.image_height = static_cast<JDIMENSION>(image.rows);
    c.input_components = image.channels();
    c.in_color_space = image.channels() == 1   ? JCS_GRAYSCALE
                       : image.channels() == 3 ? JCS_EXT_BGR
                                               : JCS_EXT_BGRA;
    jpeg_set_defaults(&c);
    jpeg_set_quality(&c, 95, TRUE);
    jpeg_start_compress(&c, TRUE);
    while (c.next_scanline < c.image_height) {
        JSAMPROW row = const_cast<JSAMPROW>(image.ptr<unsigned char>(int(c.next_scanline)));
        jpeg_write_scanlines(&c, &row, 1);
    }
    jpeg_finish_compress(&c);
    jpeg_destroy_compress(&c);
    return true;
}

std::vector<std::uint8_t> encodeJpeg(const cv::Mat& image) {
    unsigned char* buffer = nullptr;
    unsigned long size = 0;
    JpegErrors errors{};
    const bool ok = compressJpeg(image, &buffer, &size, errors);
    std::vector<std::uint8_t> out;
    if (ok) out.assign(buffer, buffer + size);
    std::free(buffer);
    if (!ok) throw RenderError(std::string("JPEG encoding failed: ") + errors.message);
    return out;
}

}  // namespace

std::vector<std::uint8_t> encodeImage(const cv::Mat& image, ImageFormat format) {
    if (image.empty() || image.depth() != CV_8U ||
        (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
        throw RenderError("cannot encode the image: it must be 8-bit gray, BGR or BGRA and not "
                          "empty");
    return format == ImageFormat::Png ? encodePng(image) : encodeJpeg(image);
}

std::string pngBytes(const cv::Mat& image) {
    const std::vector<std::uint8_t> png = encodeImage(image, ImageFormat::Png);
    return std::string(png.begin(), png.end());
}

}  // namespace sb
