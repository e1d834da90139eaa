// The --opt keys a backend takes, and their values once the backend has checked them.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace cdpr {

// One key: a positive number (tolerances, budgets), or one of some choices.
struct OptionSpec {
  OptionSpec(std::string n, std::vector<std::string> c = {})  // NOLINT: {"key"} reads well
      : name(std::move(n)), choices(std::move(c)) {}
  std::string name;
  std::vector<std::string> choices;  // empty: the value is a number
};

// Checked values: a backend reads them with its own defaults.
class OptionValues {
 public:
  double number(const std::string& key, double fallback) const;
  std::string choice(const std::string& key, const std::string& fallback) const;
  bool has(const std::string& key) const { return numbers_.count(key) || choices_.count(key); }
  void setNumber(const std::string& key, double value) { numbers_[key] = value; }
  void setChoice(const std::string& key, const std::string& value) { choices_[key] = value; }

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> choices_;
};

}  // namespace cdpr
