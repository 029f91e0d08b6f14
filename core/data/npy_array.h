// Reading NumPy .npy arrays (format 1.0, 2.0, 3.0; little-endian numeric dtypes, C order).
#pragma once

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sb {

// An open .npy file whose header has been read and checked against the file's size; the data
// is read in pieces, so a large array never sits in memory twice (raw and converted).
// Throws InputError naming the file and the header key at fault (magic, version, 'descr',
// 'fortran_order', 'shape') or the size mismatch of truncated data.
class NpyFile {
public:
    explicit NpyFile(const std::filesystem::path& file);
    const std::string& dtype() const { return dtype_; }  // as in the header, e.g. "<f8"
    const std::vector<std::size_t>& shape() const { return shape_; }  // C order
    std::size_t elements() const { return elements_; }
    // Elements [first, first + count) in C order, each converted to double.
    void read(std::size_t first, std::size_t count, double* out);

private:
    std::filesystem::path file_;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> in_;
    std::string dtype_;
    std::vector<std::size_t> shape_;
    std::size_t elements_ = 0, itemSize_ = 0, dataStart_ = 0;
    char kind_ = 'f';  // 'f' float, 'i' signed, 'u' unsigned
    std::vector<char> buffer_;
};

struct NpyArray {
    std::string dtype;
    std::vector<std::size_t> shape;
    std::vector<double> data;  // every element converted to double, C order
};

// The whole array at once (small arrays: time files).
NpyArray readNpyArray(const std::filesystem::path& file);

// "(3, 100, 8)" for messages.
std::string shapeText(const std::vector<std::size_t>& shape);

}  // namespace sb
