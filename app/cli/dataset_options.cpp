// Reading the dataset options from the command line and reporting import problems.
#include "app/cli/dataset_options.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "core/data/importer.h"

namespace sb::cli {

std::vector<OptionSpec> importOptionSpecs() {
    return {
        {"channels", "A,B,...", "channels to keep, in this order (default: every numeric one)",
         true},
        {"demo-column", "COLUMN", "split one CSV file into demonstrations by this column"},
        {"time-column", "COLUMN", "the time column (default: detected from the header)"},
        {"time-file", "FILE", "npy only: time vector, shape (T,) or (N, T)"},
        {"resample", "N", "resample every demonstration to N samples"},
        {"hdf5-filter", "NAME", "robomimic HDF5 only: the demos listed in mask/NAME"},
        {"position", "A,B,C", "the end-effector position columns (default: detected)"},
        {"position-unit", "m|cm|mm", "the position's unit (default: detected)"},
        {"orientation", "FORM:A,B,C[,D]|none",
         "FORM is quat-xyzw, quat-wxyz, rpy-rad, rpy-deg (fixed axes X-Y-Z) or rotvec; none = "
         "a fixed orientation (default: detected)"},
        {"gripper", "NAME|none", "the gripper column (default: detected)"},
        {"gripper-open", "V", "the gripper's value when open (default: the largest seen)"},
        {"gripper-closed", "V", "the gripper's value when closed (default: the smallest seen)"},
        {"time-unit", "s|ms|us|ns", "the time column's unit (default: detected)"},
        {"frame", "X,Y,Z[,QX,QY,QZ,QW]",
         "the data frame's pose in the robot base frame (default: identity)"},
        {"pose-map", "FILE", "all of the above as JSON (docs/formats.md); flags override it"},
    };
}

namespace {

std::vector<double> numbers(const ParsedArgs& args, const std::string& option) {
    std::vector<double> out;
    for (const std::string& item : args.list(option)) {
        std::size_t used = 0;
        double v = 0;
        try {
            v = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != item.size() || !std::isfinite(v))
            throw UsageError("--" + option + ": '" + item + "' is not a number");
        out.push_back(v);
    }
    return out;
}

double number(const ParsedArgs& args, const std::string& option) {
    const std::vector<double> v = numbers(args, option);
    if (v.size() != 1) throw UsageError("--" + option + " takes one number");
    return v.front();
}

void readOrientation(const std::string& text, PoseMapSpec& spec) {
    if (text == "none") {
        spec.orientationForm = OrientationForm::None;
        spec.orientation.clear();
        return;
    }
    const auto colon = text.find(':');
    const std::string form = text.substr(0, colon);
    const auto f = orientationFormNamed(form);
    if (!f || *f == OrientationForm::None) {
        throw UsageError("--orientation " + text +
                         ": expected quat-xyzw, quat-wxyz, rpy-rad, rpy-deg or rotvec, then "
                         ":COLUMNS (or none)");
    }
    spec.orientationForm = *f;
    spec.orientation.clear();
    if (colon == std::string::npos) return;  // the columns are detected
    std::string rest = text.substr(colon + 1);
    for (std::size_t at = 0; at <= rest.size();) {
        const std::size_t comma = std::min(rest.find(',', at), rest.size());
        if (comma > at) spec.orientation.push_back(rest.substr(at, comma - at));
        at = comma + 1;
    }
    const std::size_t want =
        (*f == OrientationForm::QuatXyzw || *f == OrientationForm::QuatWxyz) ? 4 : 3;
    if (spec.orientation.size() != want) {
        throw UsageError("--orientation " + text + ": " + form + " takes " + std::to_string(want) +
                         " columns");
    }
}

PoseMapSpec poseSpecFrom(const ParsedArgs& args) {
    PoseMapSpec spec;
    if (auto f = args.value("pose-map")) spec = loadPoseMapSpec(*f);
    if (args.has("position")) {
        spec.position = args.list("position");
        if (spec.position.size() != 3) throw UsageError("--position takes three columns: A,B,C");
    }
    if (auto u = args.value("position-unit")) {
        spec.positionUnit = lengthUnitNamed(*u);
        if (!spec.positionUnit)
            throw UsageError("--position-unit " + *u + ": expected m, cm or mm");
    }
    if (auto o = args.value("orientation")) readOrientation(*o, spec);
    if (auto g = args.value("gripper")) spec.gripper = *g == "none" ? "" : *g;
    if (args.has("gripper-open")) spec.gripperOpen = number(args, "gripper-open");
    if (args.has("gripper-closed")) spec.gripperClosed = number(args, "gripper-closed");
    if (spec.gripperOpen && spec.gripperClosed && *spec.gripperOpen == *spec.gripperClosed)
        throw UsageError("--gripper-open and --gripper-closed must differ");
    if (auto u = args.value("time-unit")) {
        spec.timeUnit = timeUnitNamed(*u);
        if (!spec.timeUnit) throw UsageError("--time-unit " + *u + ": expected s, ms, us or ns");
    }
    if (args.has("frame")) {
        const std::vector<double> f = numbers(args, "frame");
        if (f.size() != 3 && f.size() != 7)
            throw UsageError("--frame takes X,Y,Z or X,Y,Z,QX,QY,QZ,QW");
        spec.frameTranslation = Eigen::Vector3d(f[0], f[1], f[2]);
        if (f.size() == 7) {
            const Eigen::Quaterniond q(f[6], f[3], f[4], f[5]);
            if (std::abs(q.norm() - 1.0) > 1e-3)
                throw UsageError(
                    "--frame: the rotation QX,QY,QZ,QW is not a unit quaternion (norm " +
                    std::to_string(q.norm()) + ")");
            spec.frameRotation = q.normalized();
        }
    }
    return spec;
}

}  // namespace

bool hasImportOptions(const ParsedArgs& args) {
    for (const OptionSpec& o : importOptionSpecs()) {
        if (args.has(o.name)) return true;
    }
    return false;
}

ImportOptions importOptionsFrom(const ParsedArgs& args) {
    ImportOptions options;
    options.channels = args.list("channels");
    options.demoColumn = args.valueOr("demo-column", "");
    options.timeColumn = args.valueOr("time-column", "");
    if (auto f = args.value("time-file")) options.timeFile = std::filesystem::absolute(*f);
    options.resample = args.intValue("resample", 0, 2, 1000000);
    options.hdf5Filter = args.valueOr("hdf5-filter", "");
    options.pose = poseSpecFrom(args);
    return options;
}

int printProblems(const std::vector<Diagnostic>& problems, std::ostream& out) {
    int errors = 0;
    std::vector<std::filesystem::path> skipped;
    for (const Diagnostic& d : problems) {
        out << d.text() << '\n';
        if (d.severity != Severity::Error) continue;
        ++errors;
        if (std::find(skipped.begin(), skipped.end(), d.file) == skipped.end()) {
            skipped.push_back(d.file);
        }
    }
    if (!skipped.empty()) {
        out << "skipped " << skipped.size() << (skipped.size() == 1 ? " file:" : " files:");
        for (const auto& f : skipped) out << ' ' << f.string();
        out << '\n';
    }
    return errors;
}

ImportResult importAndReport(const std::filesystem::path& path, const ImportOptions& options,
                             std::ostream& mapOut) {
    ImportResult result = importDataset(path, options);
    printProblems(result.problems, std::cerr);
    mapOut << describePoseMap(result.dataset.poseMap) << '\n';
    if (result.dataset.demos.empty()) {
        throw std::runtime_error("no demonstration could be loaded from " + path.string());
    }
    return result;
}

}  // namespace sb::cli
