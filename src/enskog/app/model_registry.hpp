// Name -> run loop for `[system] model`, so that each model is one file plus one
// registration line. The names are those of run_config's model_names().
#pragma once

#include <string>

#include "enskog/app/run_context.hpp"

namespace enskog {

using ModelRunner = void (*)(RunContext& context);

void run_soft_model(RunContext& context);
void run_hard_model(RunContext& context);

// Throws enskog::Error naming system.model if the name is not registered.
ModelRunner model_runner(const std::string& name);

}  // namespace enskog
