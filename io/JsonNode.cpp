#include "io/JsonNode.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/CableParameters.hpp"
#include "problem/InputError.hpp"

namespace cdpr {

JsonNode::JsonNode(const nlohmann::ordered_json& value, std::string file, std::string path)
    : value_(value), file_(std::move(file)), path_(std::move(path)) {}

std::string JsonNode::relativeFile(const std::string& what) const {
  const std::filesystem::path path = std::filesystem::path(file_).parent_path() / string();
  std::error_code error;
  if (!std::filesystem::exists(path, error))
    fail("no " + what + " file at " + path.string() + (error ? " (" + error.message() + ")" : ""));
  return path.string();
}

nlohmann::ordered_json JsonNode::parseFile(const std::string& file) {
  std::error_code error;
  if (std::filesystem::is_directory(file, error))
    throw InputError(file, "", "is a directory, not a JSON file");
  std::ifstream in(file);
  if (!in) throw InputError(file, "", "cannot open the file");
  try {
    return nlohmann::ordered_json::parse(in, nullptr, true, /*ignore_comments=*/true);
  } catch (const nlohmann::ordered_json::parse_error& e) {
    std::string what = e.what();
    const auto colon = what.find("parse error");
    throw InputError(file, "",
                     "invalid JSON (" + (colon == std::string::npos ? what : what.substr(colon)) +
                         "); NaN and infinity are not numbers in JSON");
  } catch (const nlohmann::ordered_json::out_of_range&) {
    throw InputError(file, "", "a number is too large to be represented (over 1.8e308)");
  } catch (const std::ios_base::failure& e) {
    throw InputError(file, "", std::string("cannot be read (") + e.what() + ")");
  }
}

void JsonNode::fail(const std::string& problem) const { throw InputError(file_, path_, problem); }

namespace {
std::string typeName(const nlohmann::ordered_json& v) { return v.type_name(); }
}  // namespace

void JsonNode::requireObject() const {
  if (!value_.is_object()) fail("expected an object, found " + typeName(value_));
}

void JsonNode::allowOnly(std::initializer_list<const char*> keys) const {
  allowOnly(std::vector<std::string>(keys.begin(), keys.end()));
}

void JsonNode::allowOnly(const std::vector<std::string>& keys) const {
  requireObject();
  for (const auto& item : value_.items()) {
    bool known = false;
    for (const std::string& k : keys) known = known || item.key() == k;
    if (!known) {
      std::string list;
      for (const std::string& k : keys) list += (list.empty() ? "" : ", ") + k;
      throw InputError(file_, path_.empty() ? item.key() : path_ + "." + item.key(),
                       "unknown key (expected one of: " + list + ")");
    }
  }
}

bool JsonNode::has(const std::string& key) const {
  return value_.is_object() && value_.contains(key);
}

JsonNode JsonNode::operator[](const std::string& key) const {
  requireObject();
  const std::string child = path_.empty() ? key : path_ + "." + key;
  if (!value_.contains(key)) throw InputError(file_, child, "missing");
  return JsonNode(value_.at(key), file_, child);
}

std::optional<JsonNode> JsonNode::find(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

std::size_t JsonNode::size(std::size_t min, std::size_t max) const {
  if (!value_.is_array()) fail("expected a list, found " + typeName(value_));
  const std::size_t n = value_.size();
  if (n < min || n > max) {
    std::ostringstream s;
    s << "expected ";
    if (min == max)
      s << min;
    else if (max == SIZE_MAX)
      s << "at least " << min;
    else
      s << min << " to " << max;
    s << " entries, found " << n;
    fail(s.str());
  }
  return n;
}

JsonNode JsonNode::operator[](std::size_t i) const {
  size();
  return JsonNode(value_.at(i), file_, path_ + "[" + std::to_string(i) + "]");
}

double JsonNode::number() const {
  if (!value_.is_number()) fail("expected a number, found " + typeName(value_));
  const double x = value_.get<double>();
  if (!std::isfinite(x)) fail("not a finite number");
  return x;
}

double JsonNode::positive() const {
  const double x = number();
  if (!(x > 0)) fail("must be positive, found " + value_.dump());
  return x;
}

double JsonNode::modulus() const {
  const double x = positive();
  if (!acceptedModulus(x)) fail(modulusProblem(x));
  return x;
}

double JsonNode::nonNegative() const {
  const double x = number();
  if (!(x >= 0)) fail("must not be negative, found " + value_.dump());
  return x;
}

int JsonNode::integer(int min, int max) const {
  if (!value_.is_number_integer()) fail("expected a whole number, found " + value_.dump());
  const long long x = value_.get<long long>();
  if (x < min || x > max)
    fail("must be between " + std::to_string(min) + " and " + std::to_string(max) + ", found " +
         std::to_string(x));
  return static_cast<int>(x);
}

std::string JsonNode::string() const {
  if (!value_.is_string()) fail("expected a string, found " + typeName(value_));
  return value_.get<std::string>();
}

Eigen::Vector3d JsonNode::point(int dimension) const {
  size(dimension, dimension);
  if (dimension == 2) return {(*this)[0].number(), 0.0, (*this)[1].number()};
  return {(*this)[0].number(), (*this)[1].number(), (*this)[2].number()};
}

std::pair<double, double> JsonNode::range() const {
  size(2, 2);
  const double lo = (*this)[std::size_t{0}].number(), hi = (*this)[std::size_t{1}].number();
  if (lo > hi) fail("the range is inverted (" + value_[0].dump() + " > " + value_[1].dump() + ")");
  return {lo, hi};
}

}  // namespace cdpr
