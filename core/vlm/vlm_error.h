// The one exception type of core/vlm: what went wrong talking to a vision-language model, with a
// kind the GUI can act on (ask for a key, wait, retry) and a message that never holds the key.
#pragma once

#include <string>

#include "core/util/diagnostic.h"

namespace sb {

enum class VlmErrorKind { Auth, RateLimit, Server, BadAnswer, Timeout, Cancelled, Network };

class VlmError : public Error {
public:
    VlmError(VlmErrorKind kind, const std::string& message) : Error(message), kind_(kind) {}
    VlmErrorKind kind() const { return kind_; }

private:
    VlmErrorKind kind_;
};

}  // namespace sb
