// csgeval --stats: one JSON line about a run (seconds per phase, counts, volume, area).
#pragma once

#include <string>

#include "engine/model/evaluate_model.hpp"

namespace csgeval::tools {

struct RunTimes {
  double parse = 0, representable = 0, write = 0, total = 0;
};

std::string stats_json(const std::string& input, const compile::Model& model, const compile::ModelStats& stats,
                       const RunTimes& times, size_t warnings);

}  // namespace csgeval::tools
