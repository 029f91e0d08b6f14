// Reading NumPy .npy arrays (format 1.0, 2.0, 3.0; little-endian numeric dtypes, C order).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sb {

struct NpyArray {
    std::string dtype;               // as in the header, e.g. "<f8"
    std::vector<std::size_t> shape;  // C order
    std::vector<double> data;        // every element converted to double, C order
};

// Throws InputError naming the file and the header key at fault (magic, version, 'descr',
// 'fortran_order', 'shape') or the size mismatch of truncated data.
NpyArray readNpyArray(const std::filesystem::path& file);

// "(3, 100, 8)" for messages.
std::string shapeText(const std::vector<std::size_t>& shape);

}  // namespace sb
