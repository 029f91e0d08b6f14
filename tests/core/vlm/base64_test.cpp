// Tests of base64 encoding against the RFC 4648 vectors and binary round trips.
#include "core/vlm/base64.h"

#include <gtest/gtest.h>

#include "tests/support/http_test_server.h"

namespace sb {
namespace {

TEST(Base64, EncodesTheRfc4648Vectors) {
    EXPECT_EQ(base64Encode(""), "");
    EXPECT_EQ(base64Encode("f"), "Zg==");
    EXPECT_EQ(base64Encode("fo"), "Zm8=");
    EXPECT_EQ(base64Encode("foo"), "Zm9v");
    EXPECT_EQ(base64Encode("foob"), "Zm9vYg==");
    EXPECT_EQ(base64Encode("fooba"), "Zm9vYmE=");
    EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
}

TEST(Base64, RoundTripsEveryByteValue) {
    std::string bytes;
    for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);
    for (size_t n = 0; n < 5; ++n) {
        const std::string data = bytes.substr(n);
        EXPECT_EQ(test::base64Decode(base64Encode(data)), data) << "offset " << n;
    }
}

}  // namespace
}  // namespace sb
