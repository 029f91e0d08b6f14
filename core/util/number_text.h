// One number as text through a printf format ("%.2f", "t=%.1f s"): the one place core and the
// CLI turn numbers into the short strings their messages and tables show.
#pragma once

#include <string>

namespace sb {

// `format` holds exactly one floating-point conversion. Output longer than 63 characters is cut.
std::string numberText(const char* format, double value);

}  // namespace sb
