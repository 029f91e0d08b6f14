// A dataset narrowed to some of its channels, in memory (the importer's `channels` option does
// the same while reading files).
#pragma once

#include <string>
#include <vector>

#include "core/data/demonstration.h"

namespace sb {

// A copy of the dataset with only these channels, in this order (statistics kept per channel,
// they do not depend on the other channels). Throws sb::Error naming a channel the
// dataset does not have.
Dataset selectChannels(const Dataset& dataset, const std::vector<std::string>& channels);

}  // namespace sb
