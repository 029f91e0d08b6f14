// Helpers for the data tests: a self-removing temp folder, file writers and a tiny npy writer.
#pragma once

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "core/util/diagnostic.h"
#include "tests/support/temp_dir.h"

namespace sb::test {

// Bytes of a .npy file: magic, version, padded header dict, then `data` as given.
inline std::string npyBytes(const std::string& descr, const std::string& shape,
                            const std::string& data, int major = 1, bool fortran = false) {
    std::string header = "{'descr': '" + descr +
                         "', 'fortran_order': " + (fortran ? "True" : "False") +
                         ", 'shape': " + shape + ", }";
    const std::size_t prefix = major == 1 ? 10 : 12;
    while ((prefix + header.size() + 1) % 64 != 0) header += ' ';
    header += '\n';
    std::string out = "\x93NUMPY";
    out += static_cast<char>(major);
    out += '\0';
    const std::size_t n = header.size();
    out += static_cast<char>(n & 0xff);
    out += static_cast<char>((n >> 8) & 0xff);
    if (major != 1) {
        out += static_cast<char>((n >> 16) & 0xff);
        out += static_cast<char>((n >> 24) & 0xff);
    }
    return out + header + data;
}

// Raw little-endian bytes of values (the test machine is little-endian, as is every target).
template <typename T>
std::string rawBytes(const std::vector<T>& values) {
    std::string out(values.size() * sizeof(T), '\0');
    std::memcpy(out.data(), values.data(), out.size());
    return out;
}

template <typename T>
std::string npyOf(const std::string& descr, const std::string& shape, const std::vector<T>& v,
                  int major = 1) {
    return npyBytes(descr, shape, rawBytes(v), major);
}

// Runs f, expects an InputError and returns its text ("" and a test failure otherwise).
inline std::string errorText(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.diagnostic().text();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected InputError, got: " << e.what();
        return {};
    }
    ADD_FAILURE() << "expected InputError, nothing was thrown";
    return {};
}

// Runs f, expects an InputError and returns its diagnostic.
inline Diagnostic errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.diagnostic();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected InputError, got: " << e.what();
        return {};
    }
    ADD_FAILURE() << "expected InputError, nothing was thrown";
    return {};
}

}  // namespace sb::test
