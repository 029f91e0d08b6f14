// Typed access to the fields of a JSON object, throwing InputError that names the file and the
// field path. Shared by every reader of our JSON files (scenes, discovery reports, labels).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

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
    long long integer(const std::string& key, long long min, long long max) const;
    int count(const std::string& key) const;  // an integer >= 0 that fits an int
    bool flag(const std::string& key) const;
    bool flagOr(const std::string& key, bool fallback) const;
    const nlohmann::json& array(const std::string& key) const;
    std::vector<double> numbers(const std::string& key, int n) const;
    std::vector<int> ints(const std::string& key, int min) const;
    std::vector<std::string> texts(const std::string& key) const;
    Eigen::Vector2d vec2(const std::string& key) const;
    Eigen::Vector3d vec3(const std::string& key) const;
    Eigen::Vector3d positiveVec3(const std::string& key) const;

    // Calls fn(JsonFields) for each element of the array field `key`.
    template <typename Fn>
    void forEach(const std::string& key, Fn fn) const {
        const nlohmann::json& arr = array(key);
        for (std::size_t i = 0; i < arr.size(); ++i)
            fn(JsonFields(arr[i], where(key) + "[" + std::to_string(i) + "]", file_));
    }

private:
    const nlohmann::json& obj_;
    std::string path_;
    std::filesystem::path file_;
};

// Where two JSON values differ: the path ("train.batch", "sizes[2]") and both values as JSON
// text ("not set" where one lacks the key).
struct JsonDifference {
    std::string path, was, now;
};
// The first difference (keys in order), or nothing when they are equal; keys in `ignored` are
// skipped at any depth. Numbers compare by value (8 equals 8.0).
std::optional<JsonDifference> jsonDifference(const nlohmann::json& was, const nlohmann::json& now,
                                             const std::string& path,
                                             const std::vector<std::string>& ignored = {});

}  // namespace sb
