#include "enskog/app/model_registry.hpp"

#include <map>

#include "enskog/core/error.hpp"
#include "enskog/core/names.hpp"

namespace enskog {

namespace {

const std::map<std::string, ModelRunner>& registry() {
  static const std::map<std::string, ModelRunner> runners = {
      {soft_model, &run_soft_model},
      {hard_model, &run_hard_model},
  };
  return runners;
}

}  // namespace

ModelRunner model_runner(const std::string& name) {
  const auto it = registry().find(name);
  if (it == registry().end())
    throw Error("system.model", "\"" + name + "\"", "must be one of " + quoted_list(names_of(registry())));
  return it->second;
}

}  // namespace enskog
