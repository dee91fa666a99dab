#pragma once
#include <stdexcept>
#include <string>

namespace adaptive_locomanip {

// Thrown for a bad configuration or scenario value. what() is one line naming the field and the reason.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& field, const std::string& reason)
      : std::runtime_error(field + ": " + reason), field_(field) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace adaptive_locomanip
