// Loads a URDF and its meshes for the GUI's worker thread (big meshes take seconds), with the
// package search paths from the settings.
#pragma once

#include <QString>
#include <QStringList>
#include <filesystem>
#include <memory>

#include "core/robot/robot_model.h"

namespace sb {

struct RobotLoadOutcome {
    std::filesystem::path file;               // the URDF read; the bundled UR10's when asked for
    bool bundled = false;                     // the bundled UR10 was asked for
    std::shared_ptr<const RobotModel> robot;  // null when the file could not be read
    QString error;                            // why robot is null
    double seconds = 0.0;                     // wall time of the load

    bool ok() const { return robot != nullptr; }
};

// The search path entries as core's package map: NAME=DIR names one package, any other entry is
// a folder whose subfolders are packages. Earlier entries win over later ones.
PackagePaths packagePathsFrom(const QStringList& entries);

// `file` empty: the bundled UR10. Never throws: a failure is the outcome's error.
RobotLoadOutcome runRobotLoad(const std::filesystem::path& file, const QStringList& searchPaths);

}  // namespace sb
