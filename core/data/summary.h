// Plain-text summaries of a dataset, shared by `skillbench-cli info` and the GUI.
#pragma once

#include <string>

#include "core/data/demonstration.h"

namespace sb {

// One line per demo: id, samples, duration, then each channel as name[min,max].
std::string summarizeDataset(const Dataset& dataset);
std::string summarizeDemonstration(const Dataset& dataset, const Demonstration& demo);

}  // namespace sb
