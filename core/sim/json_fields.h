// Typed access to the fields of a JSON object, throwing InputError that names the field path.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/sim/scene.h"

namespace sb {

// A view of one JSON object at a path like "objects[2]". Every accessor throws InputError with
// the file and the full field path ("objects[2].radius") when the field is missing or mistyped.
class JsonFields {
public:
    JsonFields(const nlohmann::json& obj, std::string path, const std::filesystem::path& file);

    [[noreturn]] void fail(const std::string& key, const std::string& message) const;
    std::string where(const std::string& key) const;
    const std::filesystem::path& file() const { return file_; }

    bool has(const std::string& key) const { return obj_.contains(key); }
    const nlohmann::json& at(const std::string& key) const;
    JsonFields child(const std::string& key) const;

    std::string text(const std::string& key) const;
    double number(const std::string& key) const;
    double numberOr(const std::string& key, double fallback) const;
    double positive(const std::string& key) const;
    bool flagOr(const std::string& key, bool fallback) const;
    std::vector<double> numbers(const std::string& key, int n) const;
    Eigen::Vector2d vec2(const std::string& key) const;
    Eigen::Vector3d vec3(const std::string& key) const;
    Eigen::Vector3d positiveVec3(const std::string& key) const;
    // "#rrggbb" or [r, g, b] in [0, 1].
    Color color(const std::string& key, Color fallback) const;
    // "shape": "box" with "size", or "cylinder" with "radius" and "height".
    Shape shape() const;
    // "position" plus either "orientation" [x, y, z, w] or "yaw" in degrees (default 0).
    Pose pose() const;

    // Calls fn(JsonFields) for each element of the array field `key`.
    template <typename Fn>
    void forEach(const std::string& key, Fn fn) const {
        const nlohmann::json& arr = at(key);
        if (!arr.is_array()) fail(key, "expected an array, found " + jsonTypeNameOf(arr));
        for (std::size_t i = 0; i < arr.size(); ++i) {
            fn(JsonFields(arr[i], where(key) + "[" + std::to_string(i) + "]", file_));
        }
    }

private:
    static std::string jsonTypeNameOf(const nlohmann::json& v);
    const nlohmann::json& obj_;
    std::string path_;
    std::filesystem::path file_;
};

Eigen::Quaterniond yawRotation(double degrees);

}  // namespace sb
