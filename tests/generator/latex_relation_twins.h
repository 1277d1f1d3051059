// The numeric twins of the LaTeX document's relations (latex_relation_twins.cpp).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "locogen/pipeline/derived_model.h"

namespace locogen::gen {

/// The printed value (row-major) of an item, by key, at the given values of the IR variables
/// (long double: relations are checked against 30-digit evaluations of the kernels' IR).
using LatexValueFn =
    std::function<std::vector<long double>(const std::string& key, const std::vector<long double>& vars)>;

/// A relation's value from the printed values of the items it names.
using RelationTwin =
    std::function<std::vector<long double>(const LatexValueFn& value, const std::vector<long double>& vars)>;

/// The twin of the relation the document prints for item `key` of model `m` (empty if there is none).
RelationTwin Twin(const DerivedModel& m, const std::string& key);

}  // namespace locogen::gen
