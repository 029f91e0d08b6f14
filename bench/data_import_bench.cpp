// Benchmark: importing one real-robot-sized CSV log (3,500 rows x 13 columns, 8 channels picked),
// through the pose map: detected, and given in full with a turned, shifted data frame and
// millimetres. Targets: well under 50 ms; the pose map costs at most the import's time again.
#include <benchmark/benchmark.h>

#include "core/data/importer.h"
#include "core/data/readers.h"
#include "tests/core/data/robot_log.h"

namespace {

// One 3,500-row log on disk, and the options that pick its 8 pose channels.
struct RobotLogFile {
    sb::test::TempDir dir;
    RobotLogFile() { sb::test::writeRobotLog(dir, "log", 3500, 1700148724.640); }
    std::filesystem::path file() const { return dir / "log.csv"; }
    static sb::ImportOptions options() {
        sb::ImportOptions o;
        o.channels = sb::test::kRobotChannels;
        return o;
    }
};

void BM_ImportRobotLog(benchmark::State& state) {
    const RobotLogFile log;
    sb::ImportOptions options = log.options();
    for (auto _ : state) {
        const sb::ImportResult r = sb::importDataset(log.file(), options);
        benchmark::DoNotOptimize(r.dataset.demos.size());
    }
}
BENCHMARK(BM_ImportRobotLog)->Unit(benchmark::kMillisecond);

void BM_ImportRobotLogWithGivenMap(benchmark::State& state) {
    const RobotLogFile log;
    sb::ImportOptions options = log.options();
    sb::PoseMapSpec& pose = options.pose;
    pose.position = {"p_x", "p_y", "p_z"};
    pose.positionUnit = sb::LengthUnit::Millimetre;
    pose.orientationForm = sb::OrientationForm::QuatXyzw;
    pose.orientation = {"q_x", "q_y", "q_z", "q_w"};
    pose.gripper = "gripper_position";
    pose.gripperOpen = 1.0;
    pose.gripperClosed = 0.0;
    pose.frameTranslation = Eigen::Vector3d(0.1, -0.2, 0.9);
    pose.frameRotation = Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5);
    for (auto _ : state) {
        const sb::ImportResult r = sb::importDataset(log.file(), options);
        benchmark::DoNotOptimize(r.dataset.demos.size());
    }
}
BENCHMARK(BM_ImportRobotLogWithGivenMap)->Unit(benchmark::kMillisecond);

// The two halves of an import, apart: reading the CSV (what an import did before pose maps,
// besides the same normalization), and detecting the map and converting the demo through it.
void BM_ReadRobotLogCsv(benchmark::State& state) {
    const RobotLogFile log;
    sb::ImportOptions options = log.options();
    for (auto _ : state) {
        const sb::FileContents c = sb::readCsvFile(log.file(), options);
        benchmark::DoNotOptimize(c.demos.size());
    }
}
BENCHMARK(BM_ReadRobotLogCsv)->Unit(benchmark::kMillisecond);

void BM_PoseMapOfRobotLog(benchmark::State& state) {
    const RobotLogFile log;
    sb::ImportOptions options = log.options();
    const sb::FileContents c = sb::readCsvFile(log.file(), options);
    const sb::Demonstration& demo = c.demos.front();
    std::vector<sb::Diagnostic> problems;
    for (auto _ : state) {
        const sb::PoseMap map = sb::resolvePoseMap({}, c.channels, {&demo.values}, c.time,
                                                   demo.time[0], log.dir.path());
        const Eigen::MatrixXd converted =
            sb::toPoseChannels(map, c.channels, demo.values, demo.source, demo.lines, problems);
        benchmark::DoNotOptimize(converted.data());
    }
}
BENCHMARK(BM_PoseMapOfRobotLog)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
