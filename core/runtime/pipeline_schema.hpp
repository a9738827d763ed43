// The documented keys of a pipeline's host sections: [data], [reproduction],
// [perturbation], [output] and the top level. Plugin sections ([encoder],
// [controller], [robot]) are checked against the plugin's own schema.
#pragma once

#include "core/runtime/param_schema.hpp"

namespace mimic {

const ParamSchema& top_level_schema();
const ParamSchema& data_schema();
const ParamSchema& reproduction_schema();
const ParamSchema& perturbation_schema();
const ParamSchema& output_schema();

}  // namespace mimic
