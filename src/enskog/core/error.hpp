// The one exception type of enskog. It is thrown where input enters (config keys,
// command-line arguments, files) and names the offending key and what is allowed.
#pragma once

#include <stdexcept>
#include <string>

namespace enskog {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  // "key 'contact.restitution' = 1.5: must be in (0, 1]"
  Error(const std::string& key, const std::string& value, const std::string& allowed)
      : std::runtime_error("key '" + key + "' = " + value + ": " + allowed), key_(key) {}

  [[nodiscard]] const std::string& key() const { return key_; }

 private:
  std::string key_;
};

}  // namespace enskog
