// Typed JSON field access with errors that name the file and the field.
#include "core/util/json_fields.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <set>

#include "core/util/diagnostic.h"
#include "core/util/text_file.h"

namespace sb {

using nlohmann::json;

JsonFields::JsonFields(const json& obj, std::string path, const std::filesystem::path& file)
    : obj_(obj), path_(std::move(path)), file_(file) {
    if (!obj_.is_object()) fail("", "expected an object, found " + jsonTypeName(obj_));
}

void JsonFields::fail(const std::string& key, const std::string& message) const {
    failAt(file_, 0, 0, message, where(key));
}

std::string JsonFields::where(const std::string& key) const {
    if (key.empty()) return path_;
    return path_.empty() ? key : path_ + "." + key;
}

const json& JsonFields::at(const std::string& key) const {
    if (!obj_.contains(key)) fail(key, "missing field");
    return obj_.at(key);
}

JsonFields JsonFields::child(const std::string& key) const {
    return JsonFields(at(key), where(key), file_);
}

std::string JsonFields::text(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_string()) fail(key, "expected a string, found " + jsonTypeName(v));
    return v.get<std::string>();
}

double JsonFields::number(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number()) fail(key, "expected a number, found " + jsonTypeName(v));
    return v.get<double>();
}

double JsonFields::numberOr(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
}

double JsonFields::positive(const std::string& key) const {
    const double d = number(key);
    if (d <= 0.0) fail(key, "must be greater than 0");
    return d;
}

long long JsonFields::integer(const std::string& key, long long min, long long max) const {
    const json& v = at(key);
    if (!v.is_number_integer()) fail(key, "expected an integer, found " + jsonTypeName(v));
    if (v.is_number_unsigned() &&
        v.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<long long>::max()))
        fail(key, "is too large");
    const long long n = v.get<long long>();
    if (n < min || n > max)
        fail(key,
             std::to_string(n) + " is outside " + std::to_string(min) + ".." + std::to_string(max));
    return n;
}

int JsonFields::count(const std::string& key) const {
    return int(integer(key, 0, std::numeric_limits<int>::max()));
}

bool JsonFields::flag(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_boolean()) fail(key, "expected true or false, found " + jsonTypeName(v));
    return v.get<bool>();
}

bool JsonFields::flagOr(const std::string& key, bool fallback) const {
    return has(key) ? flag(key) : fallback;
}

const json& JsonFields::array(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_array()) fail(key, "expected an array, found " + jsonTypeName(v));
    return v;
}

std::vector<double> JsonFields::numbers(const std::string& key, int n) const {
    const json& v = at(key);
    const std::string expected = "expected an array of " + std::to_string(n) + " numbers";
    if (!v.is_array() || static_cast<int>(v.size()) != n) fail(key, expected);
    std::vector<double> out;
    for (int i = 0; i < n; ++i) {
        if (!v[i].is_number()) fail(key, expected);
        out.push_back(v[i].get<double>());
    }
    return out;
}

std::vector<int> JsonFields::ints(const std::string& key, int min) const {
    std::vector<int> out;
    const json& v = array(key);
    for (size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_number_integer() || v[i].get<long long>() < min ||
            v[i].get<long long>() > std::numeric_limits<int>::max())
            fail(key, "item " + std::to_string(i) + " is not an integer >= " + std::to_string(min));
        out.push_back(v[i].get<int>());
    }
    return out;
}

std::vector<std::string> JsonFields::texts(const std::string& key) const {
    std::vector<std::string> out;
    const json& v = array(key);
    for (size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_string()) fail(key, "item " + std::to_string(i) + " is not a string");
        out.push_back(v[i].get<std::string>());
    }
    return out;
}

Eigen::Vector2d JsonFields::vec2(const std::string& key) const {
    const std::vector<double> v = numbers(key, 2);
    return {v[0], v[1]};
}

Eigen::Vector3d JsonFields::vec3(const std::string& key) const {
    const std::vector<double> v = numbers(key, 3);
    return {v[0], v[1], v[2]};
}

Eigen::Vector3d JsonFields::positiveVec3(const std::string& key) const {
    const Eigen::Vector3d v = vec3(key);
    if (v.minCoeff() <= 0.0) fail(key, "every extent must be greater than 0");
    return v;
}

std::optional<JsonDifference> jsonDifference(const json& was, const json& now,
                                             const std::string& path,
                                             const std::vector<std::string>& ignored) {
    if (was.is_object() && now.is_object()) {
        std::set<std::string> keys;
        for (const auto& [key, value] : was.items()) keys.insert(key);
        for (const auto& [key, value] : now.items()) keys.insert(key);
        for (const std::string& key : keys) {
            if (std::find(ignored.begin(), ignored.end(), key) != ignored.end()) continue;
            const std::string at = path.empty() ? key : path + "." + key;
            if (!was.contains(key)) return JsonDifference{at, "not set", now[key].dump()};
            if (!now.contains(key)) return JsonDifference{at, was[key].dump(), "not set"};
            if (auto d = jsonDifference(was[key], now[key], at, ignored)) return d;
        }
        return std::nullopt;
    }
    if (was.is_array() && now.is_array() && was.size() == now.size()) {
        for (size_t i = 0; i < was.size(); ++i)
            if (auto d =
                    jsonDifference(was[i], now[i], path + "[" + std::to_string(i) + "]", ignored))
                return d;
        return std::nullopt;
    }
    if (was == now) return std::nullopt;
    return JsonDifference{path, was.dump(), now.dump()};
}

}  // namespace sb
