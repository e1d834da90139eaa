// A JSON value that knows where it comes from (file and field path), so that every complaint
// about it names both. Thin wrapper over nlohmann::ordered_json.
#pragma once

#include <Eigen/Core>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cdpr {

class JsonNode {
 public:
  JsonNode(const nlohmann::ordered_json& value, std::string file, std::string path = "");

  // Parses a file (comments allowed); throws InputError when it cannot be read or parsed.
  static nlohmann::ordered_json parseFile(const std::string& file);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const nlohmann::ordered_json& raw() const { return value_; }

  [[noreturn]] void fail(const std::string& problem) const;
  // This string field as the path of a file, relative to this JSON file's folder: the path, or a
  // failure naming the field when no such file is there or the path cannot even be looked at (a
  // name too long for the file system, say). `what` names the file's kind ("robot", "case").
  std::string relativeFile(const std::string& what) const;

  // Objects
  void requireObject() const;
  void allowOnly(std::initializer_list<const char*> keys) const;  // unknown key -> error
  void allowOnly(const std::vector<std::string>& keys) const;
  bool has(const std::string& key) const;
  JsonNode operator[](const std::string& key) const;  // required member
  std::optional<JsonNode> find(const std::string& key) const;

  // Arrays
  bool isArray() const { return value_.is_array(); }
  std::size_t size(std::size_t min = 0, std::size_t max = SIZE_MAX) const;  // array length
  JsonNode operator[](std::size_t i) const;

  // Scalars
  bool isNumber() const { return value_.is_number(); }
  bool isObject() const { return value_.is_object(); }
  double number() const;       // finite
  double positive() const;     // finite and > 0
  double modulus() const;      // a Young modulus the model accepts [Pa] (CableParameters.hpp)
  double nonNegative() const;  // finite and >= 0
  int integer(int min, int max) const;
  std::string string() const;
  // A point: [x, z] when dimension is 2 (stored with y = 0), [x, y, z] when 3.
  Eigen::Vector3d point(int dimension) const;
  // [lo, hi] with lo <= hi.
  std::pair<double, double> range() const;

 private:
  const nlohmann::ordered_json& value_;
  std::string file_;
  std::string path_;
};

}  // namespace cdpr
