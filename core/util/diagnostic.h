// Errors and warnings about user input, naming the file and the place in it.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace sb {

enum class Severity { Warning, Error };

// One problem found in an input file. line and column are 1-based; 0 means "not applicable".
// field names a JSON field, a CSV column header or an npy header key when that is clearer.
struct Diagnostic {
    Severity severity = Severity::Error;
    std::filesystem::path file;
    int line = 0;
    int column = 0;
    std::string field;
    std::string message;

    // "file:line:column: error: message (field 'x')" with the parts that apply. A field on a
    // diagnostic with a line is a CSV column and reads "(column 'x')".
    std::string text() const;
};

// The one exception family of core (docs/architecture.md, "Errors"): everything core throws
// about what a user gave it, or a caller asked of it, is an Error carrying a Diagnostic.
// what() is the diagnostic's text; an Error made from a bare message reads as that message.
class Error : public std::runtime_error {
public:
    explicit Error(Diagnostic d);
    explicit Error(const std::string& message);
    const Diagnostic& diagnostic() const { return diagnostic_; }

private:
    Diagnostic diagnostic_;
};

// A file that cannot be used: readers, scenes, projects, labels, goals, robots.
class InputError : public Error {
public:
    using Error::Error;
};

// Shorthand for readers: throw an InputError at a place in a file.
[[noreturn]] void failAt(const std::filesystem::path& file, int line, int column,
                         const std::string& message, const std::string& field = {});

}  // namespace sb
