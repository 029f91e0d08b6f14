// A demonstration (one recorded movement) and a dataset of them.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/util/diagnostic.h"
#include "core/data/pose_map.h"

namespace sb {

// One recorded movement: samples of named channels over time.
struct Demonstration {
    std::string id;                // file stem, or the value of the demo-id column
    std::filesystem::path source;  // file it came from
    Eigen::VectorXd time;          // normalized to [0, 1] after import
    Eigen::MatrixXd values;        // samples x channels, original units
    double startTime = 0.0;        // original time of the first sample (e.g. a Unix stamp)
    double duration = 0.0;         // original time span in seconds
    std::vector<int> lines;        // CSV line of each sample as read (empty otherwise): messages

    int samples() const { return static_cast<int>(values.rows()); }
};

// How a dataset was read; stored in the project so it can be re-imported identically.
struct ImportOptions {
    std::vector<std::string> channels;  // pick and order by header name; empty = all numeric
    std::string demoColumn;             // split one CSV into demos by this column; empty = off
    std::string timeColumn;             // override time-column detection; empty = detect
    std::filesystem::path timeFile;     // npy only: time vector (T,) or (N, T); empty = none
    std::string hdf5Filter;             // robomimic HDF5 only: read the demos of mask/<filter>
    int resample = 0;                   // resample every demo to this many samples; 0 = keep
    PoseMapSpec pose;                   // what the user said of the pose columns; rest detected
};

// Per-channel standardization: models see (x - mean) / scale, users see x.
struct Standardization {
    Eigen::VectorXd mean;
    Eigen::VectorXd scale;  // standard deviation, replaced by 1 for (near-)constant channels
};

struct Dataset {
    std::filesystem::path source;  // the folder or file given to the importer
    ImportOptions options;
    std::vector<std::string> channels;  // the same for every demonstration
    PoseMap poseMap;                    // how the pose channels were made from the files' columns
    std::vector<Demonstration> demos;
    Standardization stats;

    int channelCount() const { return static_cast<int>(channels.size()); }
    const Demonstration* find(const std::string& id) const;
};

// Result of importing: the dataset plus every problem seen. Files that failed are skipped and
// listed as errors; warnings (zero-variance channel, ...) do not skip anything.
struct ImportResult {
    Dataset dataset;
    std::vector<Diagnostic> problems;
    bool cancelled = false;  // stopped between two files: the dataset is empty

    bool hasErrors() const;
};

}  // namespace sb
