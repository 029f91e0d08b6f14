// Reading a robot off the GUI thread.
#include "widgets/robot_view/robot_load_task.h"

#include <chrono>
#include <exception>

#include "core/util/diagnostic.h"
#include "widgets/shell/qt_text.h"

namespace sb {

PackagePaths packagePathsFrom(const QStringList& entries) {
    PackagePaths packages;
    for (const QString& entry : entries) {
        const qsizetype eq = entry.indexOf(QLatin1Char('='));
        const QString name = entry.left(eq);
        // A folder may hold '=' too; a package name never holds a path separator.
        if (eq > 0 && !name.contains(QLatin1Char('/')) && !name.contains(QLatin1Char('\\'))) {
            packages.emplace(name.trimmed().toStdString(), toPath(entry.mid(eq + 1).trimmed()));
        } else if (!entry.trimmed().isEmpty()) {
            addPackagesUnder(toPath(entry.trimmed()), packages);
        }
    }
    return packages;
}

RobotLoadOutcome runRobotLoad(const std::filesystem::path& file, const QStringList& searchPaths) {
    RobotLoadOutcome outcome;
    outcome.bundled = file.empty();
    const auto start = std::chrono::steady_clock::now();
    try {
        outcome.file = outcome.bundled ? defaultRobotPath() : std::filesystem::absolute(file);
        outcome.robot = std::make_shared<const RobotModel>(
            loadUrdf(outcome.file, packagePathsFrom(searchPaths)));
    } catch (const InputError& e) {
        outcome.error = toQString(e.diagnostic().text());
    } catch (const std::exception& e) {
        outcome.error =
            toQString(outcome.file) + QStringLiteral(": ") + toQString(std::string(e.what()));
    }
    outcome.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return outcome;
}

}  // namespace sb
