// .npy reader: magic, version, the Python-literal header dict, then little-endian data.
#include "core/data/npy_array.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <string_view>

#include "core/util/diagnostic.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

// One value of the header dict: a string, a bool or a tuple of sizes.
struct HeaderValue {
    enum Kind { String, Bool, Tuple } kind = String;
    std::string text;
    bool flag = false;
    std::vector<std::size_t> dims;
};

// Parses the header dict, e.g. {'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }.
class HeaderParser {
public:
    HeaderParser(std::string_view text, const fs::path& file) : text_(text), file_(file) {}

    std::map<std::string, HeaderValue> parse() {
        std::map<std::string, HeaderValue> dict;
        expect('{');
        while (!accept('}')) {
            std::string key = parseString();
            expect(':');
            dict[key] = parseValue(key);
            if (!accept(',')) {
                expect('}');
                break;
            }
        }
        return dict;
    }

private:
    [[noreturn]] void fail(const std::string& what, const std::string& key = "header") const {
        failAt(file_, 0, 0,
               "malformed .npy header: " + what + " at offset " + std::to_string(pos_) + " in \"" +
                   std::string(text_) + "\"",
               key);
    }
    void skipSpace() {
        while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n')) ++pos_;
    }
    bool accept(char c) {
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == c) {
            ++pos_;
            return true;
        }
        return false;
    }
    void expect(char c) {
        if (!accept(c)) fail(std::string("expected '") + c + "'");
    }
    std::string parseString() {
        skipSpace();
        if (pos_ >= text_.size() || (text_[pos_] != '\'' && text_[pos_] != '"')) {
            fail("expected a quoted string");
        }
        const char quote = text_[pos_++];
        const std::size_t end = text_.find(quote, pos_);
        if (end == std::string_view::npos) fail("unterminated string");
        std::string s(text_.substr(pos_, end - pos_));
        pos_ = end + 1;
        return s;
    }
    std::size_t parseSize(const std::string& key) {
        skipSpace();
        std::size_t v = 0;
        const std::size_t start = pos_;
        while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') {
            if (v > std::numeric_limits<std::size_t>::max() / 10 - 1) fail("size too large", key);
            v = v * 10 + static_cast<std::size_t>(text_[pos_++] - '0');
        }
        if (pos_ == start) fail("expected a size", key);
        return v;
    }
    HeaderValue parseValue(const std::string& key) {
        HeaderValue v;
        skipSpace();
        if (text_.substr(pos_, 4) == "True" || text_.substr(pos_, 5) == "False") {
            v.kind = HeaderValue::Bool;
            v.flag = text_[pos_] == 'T';
            pos_ += v.flag ? 4 : 5;
        } else if (accept('(')) {
            v.kind = HeaderValue::Tuple;
            while (!accept(')')) {
                v.dims.push_back(parseSize(key));
                if (!accept(',')) {
                    expect(')');
                    break;
                }
            }
        } else {
            v.text = parseString();
        }
        return v;
    }

    std::string_view text_;
    const fs::path& file_;
    std::size_t pos_ = 0;
};

constexpr std::size_t kLongestHeader = 1 << 20;

struct Layout {
    std::size_t headerEnd = 0;  // offset of the first data byte
    std::string_view header;
};

Layout readPreamble(std::string_view bytes, const fs::path& file) {
    if (bytes.size() < 6 || bytes.substr(0, 6) != "\x93NUMPY") {
        failAt(file, 0, 0, "not a NumPy .npy file (the magic string \\x93NUMPY is missing)");
    }
    if (bytes.size() < 10) failAt(file, 0, 0, "truncated .npy header");
    const auto major = static_cast<unsigned char>(bytes[6]);
    const auto minor = static_cast<unsigned char>(bytes[7]);
    if (major < 1 || major > 3) {
        failAt(file, 0, 0,
               "unsupported .npy format version " + std::to_string(major) + "." +
                   std::to_string(minor) + " (1.0, 2.0 and 3.0 are read)");
    }
    auto byte = [&](std::size_t i) { return static_cast<std::size_t>(uint8_t(bytes[i])); };
    std::size_t length = byte(8) | byte(9) << 8;
    std::size_t start = 10;
    if (major >= 2) {
        if (bytes.size() < 12) failAt(file, 0, 0, "truncated .npy header");
        length |= byte(10) << 16 | byte(11) << 24;
        start = 12;
    }
    if (length > kLongestHeader) {
        failAt(file, 0, 0,
               "the .npy header claims " + std::to_string(length) +
                   " bytes (numpy writes a few hundred: a damaged file?)");
    }
    if (bytes.size() - start < length) {
        failAt(file, 0, 0,
               "truncated .npy header: " + std::to_string(length) + " bytes announced, " +
                   std::to_string(bytes.size() - start) + " present");
    }
    return {start + length, bytes.substr(start, length)};
}

struct Dtype {
    std::size_t size = 0;
    char kind = 'f';
};

Dtype parseDtype(const std::string& descr, const fs::path& file) {
    static const std::map<std::string, Dtype> known = {
        {"<f4", {4, 'f'}}, {"<f8", {8, 'f'}}, {"<i4", {4, 'i'}}, {"<i8", {8, 'i'}},
        {"|u1", {1, 'u'}}, {"|i1", {1, 'i'}}, {"<u1", {1, 'u'}}, {"<i1", {1, 'i'}}};
    auto it = known.find(descr);
    if (it != known.end()) return it->second;
    const std::string why = !descr.empty() && descr[0] == '>' ? "big-endian dtype" : "dtype";
    failAt(file, 0, 0,
           "unsupported " + why + " '" + descr + "' (supported: <f4, <f8, <i4, <i8, |u1, |i1)",
           "descr");
}

template <typename Bits>
Bits loadLittle(const char* p) {
    Bits v = 0;
    for (std::size_t i = 0; i < sizeof(Bits); ++i) {
        v |= static_cast<Bits>(static_cast<uint8_t>(p[i])) << (8 * i);
    }
    return v;
}

double element(const char* p, const Dtype& t) {
    switch (t.size) {
        case 1:
            return t.kind == 'u' ? double(uint8_t(p[0])) : double(int8_t(p[0]));
        case 4:
            if (t.kind == 'f') return std::bit_cast<float>(loadLittle<uint32_t>(p));
            return std::bit_cast<int32_t>(loadLittle<uint32_t>(p));
        default:
            if (t.kind == 'f') return std::bit_cast<double>(loadLittle<uint64_t>(p));
            return static_cast<double>(std::bit_cast<int64_t>(loadLittle<uint64_t>(p)));
    }
}

constexpr std::size_t kTooMany = std::numeric_limits<std::size_t>::max();

std::size_t neededBytes(const std::vector<std::size_t>& shape, std::size_t itemSize) {
    for (std::size_t d : shape) {
        if (d == 0) return 0;
    }
    std::size_t n = itemSize;
    for (std::size_t d : shape) {
        if (n > kTooMany / d) return kTooMany;
        n *= d;
    }
    return n;
}

const HeaderValue& headerKey(const std::map<std::string, HeaderValue>& dict, const std::string& key,
                             HeaderValue::Kind kind, const fs::path& file) {
    auto it = dict.find(key);
    if (it == dict.end()) failAt(file, 0, 0, "the .npy header has no '" + key + "'", key);
    if (it->second.kind != kind) failAt(file, 0, 0, "unexpected value type in .npy header", key);
    return it->second;
}

}  // namespace

std::string shapeText(const std::vector<std::size_t>& shape) {
    std::string s = "(";
    for (std::size_t i = 0; i < shape.size(); ++i) {
        s += (i ? ", " : "") + std::to_string(shape[i]);
    }
    return s + (shape.size() == 1 ? ",)" : ")");
}

NpyFile::NpyFile(const fs::path& file) : file_(file), in_(nullptr, &std::fclose) {
    errno = 0;
    in_.reset(std::fopen(file.c_str(), "rb"));
    if (!in_) failAt(file, 0, 0, std::string("cannot open file: ") + std::strerror(errno));
    std::error_code ec;
    const std::size_t fileSize = fs::file_size(file, ec);
    if (ec) failAt(file, 0, 0, "cannot read file: " + ec.message());
    std::string head(std::min<std::size_t>(fileSize, 12 + kLongestHeader), '\0');
    if (std::fread(head.data(), 1, head.size(), in_.get()) != head.size())
        failAt(file, 0, 0, std::string("cannot read file: ") + std::strerror(errno));
    const Layout layout = readPreamble(head, file);
    const auto dict = HeaderParser(layout.header, file).parse();
    dtype_ = headerKey(dict, "descr", HeaderValue::String, file).text;
    const Dtype type = parseDtype(dtype_, file);
    if (headerKey(dict, "fortran_order", HeaderValue::Bool, file).flag) {
        failAt(file, 0, 0,
               "Fortran-order arrays are not supported; save a C-order array "
               "(numpy.ascontiguousarray)",
               "fortran_order");
    }
    shape_ = headerKey(dict, "shape", HeaderValue::Tuple, file).dims;
    const std::size_t available = fileSize - layout.headerEnd;
    const std::size_t needed = neededBytes(shape_, type.size);
    if (needed != available) {
        const std::string need = needed == kTooMany ? "too many" : std::to_string(needed);
        failAt(file, 0, 0,
               std::string(needed > available ? "truncated data: " : "extra data: ") + "shape " +
                   shapeText(shape_) + " of " + dtype_ + " needs " + need +
                   " bytes, the file has " + std::to_string(available));
    }
    elements_ = needed / type.size;
    itemSize_ = type.size;
    kind_ = type.kind;
    dataStart_ = layout.headerEnd;
}

void NpyFile::read(std::size_t first, std::size_t count, double* out) {
    if (first > elements_ || count > elements_ - first)
        throw Error("NpyFile::read past the end of " + file_.string());
    buffer_.resize(count * itemSize_);
    errno = 0;
    if (fseeko(in_.get(), off_t(dataStart_ + first * itemSize_), SEEK_SET) != 0 ||
        std::fread(buffer_.data(), 1, buffer_.size(), in_.get()) != buffer_.size())
        failAt(file_, 0, 0, std::string("cannot read file: ") + std::strerror(errno));
    const Dtype type{itemSize_, kind_};
    for (std::size_t i = 0; i < count; ++i) out[i] = element(buffer_.data() + i * itemSize_, type);
}

NpyArray readNpyArray(const fs::path& file) {
    NpyFile in(file);
    NpyArray array{in.dtype(), in.shape(), std::vector<double>(in.elements())};
    in.read(0, in.elements(), array.data.data());
    return array;
}

}  // namespace sb
