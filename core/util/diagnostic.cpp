// Formatting of input diagnostics in the compiler style editors know how to jump to.
#include "core/util/diagnostic.h"

namespace sb {

std::string Diagnostic::text() const {
    std::string out;
    if (!file.empty()) {
        out += file.string();
        if (line > 0) {
            out += ':' + std::to_string(line);
            if (column > 0) out += ':' + std::to_string(column);
        }
        out += ": ";
    }
    out += severity == Severity::Error ? "error: " : "warning: ";
    out += message;
    if (!field.empty()) {
        // A field next to a line number is a column of a text table (CSV); otherwise it is a
        // JSON path or a header key.
        out += line > 0 ? " (column '" : " (field '";
        out += field + "')";
    }
    return out;
}

Error::Error(Diagnostic d) : std::runtime_error(d.text()), diagnostic_(std::move(d)) {}

Error::Error(const std::string& message)
    : std::runtime_error(message), diagnostic_{Severity::Error, {}, 0, 0, {}, message} {}

void failAt(const std::filesystem::path& file, int line, int column, const std::string& message,
            const std::string& field) {
    Diagnostic d;
    d.file = file;
    d.line = line;
    d.column = column;
    d.field = field;
    d.message = message;
    throw InputError(std::move(d));
}

}  // namespace sb
