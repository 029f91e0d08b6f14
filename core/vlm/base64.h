// Base64 (RFC 4648, with padding) for the images sent inline to the VLM providers.
#pragma once

#include <string>
#include <string_view>

namespace sb {

std::string base64Encode(std::string_view bytes);

}  // namespace sb
