// Conversions between core's std types and Qt strings, in one place so paths stay UTF-8.
#pragma once

#include <QString>
#include <filesystem>
#include <string>

namespace sb {

inline QString toQString(const std::string& text) { return QString::fromStdString(text); }

inline QString toQString(const std::filesystem::path& path) {
    return QString::fromStdString(path.string());
}

inline std::filesystem::path toPath(const QString& path) {
    return std::filesystem::path(path.toStdString());
}

}  // namespace sb
