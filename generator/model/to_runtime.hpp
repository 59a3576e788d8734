// The numeric runtime's model of a Model: the bridge from the symbolic side to runtime/, kept
// apart from model.hpp so that the central type depends on nothing downstream of it.
#pragma once

#include <ginac/ginac.h>

#include "eomgen/model.hpp"
#include "model/model.hpp"

namespace eomgen::model {

/// The numeric runtime model at the parameters' defaults (or at `values`): the tree, its tips and
/// the floating base, with link frames {i} at the links' centres of mass, as in the notes.
eomgen::Model<double> to_runtime(const Model& model);
eomgen::Model<double> to_runtime(const Model& model, const GiNaC::exmap& values);

}  // namespace eomgen::model
