// PNG and JPEG encoding (libpng, libjpeg): what OpenCV decodes again, and what bad images get.
#include "core/render/image_codec.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/render/gl_renderer.h"

namespace sb {
namespace {

cv::Mat gradient(int type) {
    cv::Mat image(37, 53, type);  // odd sizes: rows are padded in neither format
    for (int y = 0; y < image.rows; ++y)
        for (int x = 0; x < image.cols * image.channels(); ++x)
            image.ptr<unsigned char>(y)[x] = static_cast<unsigned char>((3 * x + 7 * y) % 256);
    return image;
}

cv::Mat decode(const std::vector<std::uint8_t>& bytes) {
    return cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
}

TEST(ImageCodec, PngIsLosslessForGrayBgrAndBgra) {
    for (int type : {CV_8UC1, CV_8UC3, CV_8UC4}) {
        const cv::Mat image = gradient(type);
        const cv::Mat back = decode(encodeImage(image, ImageFormat::Png));
        ASSERT_EQ(back.type(), image.type());
        EXPECT_EQ(cv::norm(image, back, cv::NORM_INF), 0.0) << "type " << type;
    }
    // A view into a larger image (rows not contiguous) encodes what it shows.
    const cv::Mat big = gradient(CV_8UC3);
    const cv::Mat part = big(cv::Rect(5, 4, 20, 10));
    EXPECT_EQ(cv::norm(part, decode(encodeImage(part, ImageFormat::Png)), cv::NORM_INF), 0.0);
    EXPECT_EQ(pngBytes(part).substr(1, 3), "PNG");
}

TEST(ImageCodec, JpegKeepsColoursInBgrOrder) {
    cv::Mat image(32, 32, CV_8UC3, cv::Scalar(200, 40, 10));  // blue-ish in BGR
    const cv::Mat back = decode(encodeImage(image, ImageFormat::Jpeg));
    ASSERT_EQ(back.size(), image.size());
    ASSERT_EQ(back.type(), CV_8UC3);
    EXPECT_LT(cv::norm(image, back, cv::NORM_INF), 8.0);
    const cv::Mat gray(16, 24, CV_8UC1, cv::Scalar(90));
    EXPECT_EQ(decode(encodeImage(gray, ImageFormat::Jpeg)).type(), CV_8UC1);
}

TEST(ImageCodec, ImagesItCannotEncodeAreRefused) {
    for (const cv::Mat& bad : {cv::Mat(), cv::Mat(4, 4, CV_32FC3, cv::Scalar(0.5)),
                               cv::Mat(4, 4, CV_8UC2, cv::Scalar(1))}) {
        try {
            encodeImage(bad, ImageFormat::Png);
            ADD_FAILURE() << "no error";
        } catch (const RenderError& e) {
            EXPECT_NE(std::string(e.what()).find("8-bit gray, BGR or BGRA"), std::string::npos);
        }
    }
}

}  // namespace
}  // namespace sb
