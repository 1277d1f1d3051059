// The models compiled into this build of locogen (models/*.yaml), for tools and the CLI.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include <locogen/runtime/model.h>

namespace locogen::models {

/// The built-in models, in models/CMakeLists.txt order.
std::span<const runtime::ModelInfo* const> BuiltinModels() noexcept;

/// The LaTeX document of built-in model `model` as the build emitted it (generated/<model>/
/// <model>.tex, or the build's own where it derives the models); empty for another name.
std::string BuiltinDocument(std::string_view model);

}  // namespace locogen::models
