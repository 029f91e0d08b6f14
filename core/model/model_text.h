// Plain-text views of training and models, shared by skillbench-cli and the GUI's log.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/data/demonstration.h"
#include "core/model/trainer.h"
#include "core/model/vq_cnmp.h"

namespace sb {

// "iteration 100/2000 nll=-1.234 vq=0.0123 loss=-1.220 codes=3/10 usage=5,0,3,..."
std::string formatProgress(const TrainProgress& progress);

// Header "t,<column>...,sigma_<ch>..." then one row per time. The mean is in the log's own
// columns and units (through the model's pose map: position unit and frame, orientation form,
// gripper scale); sigma is per pose channel (metres in the base frame, quaternion parts, gripper
// 0..1) and per plain channel.
std::string decodingToCsv(const VqCnmp& model, const Decoding& decoding);

// Forced assignment from a JSON object {demo id: code} (integer) or {demo id: "skill"} (string
// labels become codes 0, 1, ... in sorted order). Demos not in the file stay free (-1); ids
// that match no demo are added to `warnings`. Throws InputError naming the file and field.
std::vector<int> loadAssignment(const std::filesystem::path& file, const Dataset& dataset,
                                int codes, std::vector<std::string>& warnings);

}  // namespace sb
