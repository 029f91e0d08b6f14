// The one exception type of core/vlm: what went wrong talking to a vision-language model, with a
// kind the GUI can act on (ask for a key, wait, retry) and a message that never holds the key.
#pragma once

#include <stdexcept>
#include <string>

namespace sb {

enum class VlmErrorKind { Auth, RateLimit, Server, BadAnswer, Timeout, Cancelled, Network };

class VlmError : public std::runtime_error {
public:
    VlmError(VlmErrorKind kind, const std::string& message)
        : std::runtime_error(message), kind_(kind) {}
    VlmErrorKind kind() const { return kind_; }

private:
    VlmErrorKind kind_;
};

}  // namespace sb
