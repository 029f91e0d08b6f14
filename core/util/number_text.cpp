#include "core/util/number_text.h"

#include <cstdio>

namespace sb {

std::string numberText(const char* format, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

}  // namespace sb
