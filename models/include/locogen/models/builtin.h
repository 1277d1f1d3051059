// The models compiled into this build of locogen (models/*.yaml), for tools and the CLI.
#pragma once

#include <span>

#include <locogen/runtime/model.h>

namespace locogen::models {

/// The built-in models, in models/CMakeLists.txt order.
std::span<const runtime::ModelInfo* const> BuiltinModels() noexcept;

}  // namespace locogen::models
