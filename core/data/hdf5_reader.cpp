// robomimic HDF5 demonstrations: data/<demo>/obs/<key> (T x width), one demo per group under
// data, optionally only those listed in mask/<filter>. Every observation of one or two
// dimensions becomes channels named <key>_<i> (robot0_eef_pos_0 ...), which the pose map detects.
// robomimic stores no time: samples are taken at its 20 Hz control rate.
// libhdf5 1.10 (Debian 12) crashes on some damaged files (tests/fuzz found a NULL read in
// H5F__accum_read), so the file is read in a child process that sends the demos back over a
// pipe: such a file costs an error naming it, never the program and the user's unsaved work.
#include <fcntl.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

#include "core/data/readers.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

constexpr double kRobomimicRate = 20.0;  // samples per second

// Closes an HDF5 handle when it goes out of scope.
class Handle {
public:
    Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() {
        if (id_ >= 0) close_(id_);
    }
    hid_t get() const { return id_; }
    bool ok() const { return id_ >= 0; }

private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

// A damaged file can claim any shape. Its values must fit in the bytes the file stores for the
// dataset (gzip expands data about 1000 times at most), so a false claim is refused before
// memory is allocated for it.
void checkStoredSize(hid_t set, hsize_t rows, hsize_t width, std::size_t itemBytes,
                     const fs::path& path, const std::string& where) {
    const long double claimed = (long double)rows * (long double)width * (long double)itemBytes;
    const long double stored = (long double)H5Dget_storage_size(set);
    if (claimed <= 1100.0L * stored + 1e6L) return;
    failAt(path, 0, 0,
           "claims " + std::to_string(rows) + " x " + std::to_string(width) +
               " values but stores only " + std::to_string((unsigned long long)stored) +
               " bytes (a damaged file?)",
           where);
}

std::vector<std::string> childNames(hid_t group) {
    std::vector<std::string> names;
    H5Literate(
        group, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr,
        [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
            static_cast<std::vector<std::string>*>(out)->push_back(name);
            return 0;
        },
        &names);
    return names;
}

bool hasChild(hid_t group, const std::string& name) {
    return H5Lexists(group, name.c_str(), H5P_DEFAULT) > 0;
}

// "demo_2" before "demo_10".
bool demoLess(const std::string& a, const std::string& b) {
    const auto digits = [](const std::string& s) {
        const auto at = s.find_last_not_of("0123456789");
        return at == std::string::npos ? s.size() : at + 1;
    };
    const std::size_t da = digits(a), db = digits(b);
    if (a.substr(0, da) != b.substr(0, db) || da == a.size() || db == b.size()) return a < b;
    return std::stoll(a.substr(da)) < std::stoll(b.substr(db));
}

// The demo names listed in mask/<filter> (fixed- or variable-length strings).
std::vector<std::string> maskNames(hid_t file, const std::string& filter, const fs::path& path) {
    const std::string where = "mask/" + filter;
    if (!hasChild(file, "mask") || H5Lexists(file, where.c_str(), H5P_DEFAULT) <= 0) {
        std::string have;
        if (hasChild(file, "mask")) {
            const Handle mask(H5Gopen2(file, "mask", H5P_DEFAULT), H5Gclose);
            for (const std::string& n : childNames(mask.get()))
                have += (have.empty() ? "" : ", ") + n;
        }
        failAt(path, 0, 0,
               "no filter '" + filter +
                   "' in the file (filters: " + (have.empty() ? std::string("none") : have) + ")",
               where);
    }
    const Handle set(H5Dopen2(file, where.c_str(), H5P_DEFAULT), H5Dclose);
    const Handle type(H5Dget_type(set.get()), H5Tclose);
    const Handle space(H5Dget_space(set.get()), H5Sclose);
    if (H5Tget_class(type.get()) != H5T_STRING || H5Sget_simple_extent_ndims(space.get()) != 1)
        failAt(path, 0, 0, "expected a list of demo names", where);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space.get(), &n, nullptr);
    std::vector<std::string> names;
    const bool variable = H5Tis_variable_str(type.get()) > 0;
    checkStoredSize(set.get(), n, 1, variable ? sizeof(char*) : H5Tget_size(type.get()), path,
                    where);
    if (variable) {
        std::vector<char*> text(n);
        const Handle memType(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(memType.get(), H5T_VARIABLE);
        if (H5Dread(set.get(), memType.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()) < 0)
            failAt(path, 0, 0, "cannot read the demo names", where);
        for (char* t : text) names.emplace_back(t ? t : "");
        H5Dvlen_reclaim(memType.get(), space.get(), H5P_DEFAULT, text.data());
    } else {
        const std::size_t width = H5Tget_size(type.get());
        std::vector<char> bytes(n * width);
        if (H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0)
            failAt(path, 0, 0, "cannot read the demo names", where);
        for (hsize_t i = 0; i < n; ++i) {
            std::string name(bytes.data() + i * width, width);
            name.erase(std::find(name.begin(), name.end(), '\0'), name.end());
            names.push_back(name);
        }
    }
    return names;
}

struct Observation {
    std::string key;
    hsize_t rows = 0, width = 0;
    std::vector<double> values;  // rows x width, row-major
};

// Every numeric observation of rank 1 or 2 under `obsPath` (images, rank 3+, are left out).
std::vector<Observation> readObservations(hid_t file, const std::string& obsPath,
                                          const fs::path& path) {
    const Handle obs(H5Gopen2(file, obsPath.c_str(), H5P_DEFAULT), H5Gclose);
    if (!obs.ok()) failAt(path, 0, 0, "missing group", obsPath);
    std::vector<Observation> out;
    for (const std::string& key : childNames(obs.get())) {
        const std::string where = obsPath + "/" + key;
        const Handle set(H5Dopen2(obs.get(), key.c_str(), H5P_DEFAULT), H5Dclose);
        if (!set.ok()) continue;  // a group, not a dataset
        const Handle type(H5Dget_type(set.get()), H5Tclose);
        const H5T_class_t kind = H5Tget_class(type.get());
        if (kind != H5T_FLOAT && kind != H5T_INTEGER) continue;
        const Handle space(H5Dget_space(set.get()), H5Sclose);
        const int rank = H5Sget_simple_extent_ndims(space.get());
        if (rank < 1 || rank > 2) continue;
        hsize_t dims[2] = {0, 1};
        H5Sget_simple_extent_dims(space.get(), dims, nullptr);
        Observation o{key, dims[0], rank == 2 ? dims[1] : 1, {}};
        checkStoredSize(set.get(), o.rows, o.width, sizeof(double), path, where);
        o.values.resize(o.rows * o.width);
        if (H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, o.values.data()) <
            0)
            failAt(path, 0, 0, "cannot read the dataset", where);
        for (double v : o.values)
            if (!std::isfinite(v)) failAt(path, 0, 0, "non-finite value", where);
        out.push_back(std::move(o));
    }
    // The end effector first, so a map reads naturally; the rest by name.
    std::stable_partition(out.begin(), out.end(), [](const Observation& o) {
        return o.key.find("eef") != std::string::npos || o.key.find("gripper") != std::string::npos;
    });
    return out;
}

// One demo's observations side by side as channels <key>_<i>, picked by options.channels.
// `channels`: the first demo's, which every later one must match (set by the first).
Demonstration readDemo(hid_t file, const std::string& demo, const ImportOptions& options,
                       const fs::path& path, std::vector<std::string>& channels) {
    const std::string group = "data/" + demo;
    const std::vector<Observation> obs = readObservations(file, group + "/obs", path);
    if (obs.empty()) failAt(path, 0, 0, "no numeric observations", group + "/obs");
    std::vector<std::string> names;
    for (const Observation& o : obs) {
        if (o.rows != obs.front().rows) {
            failAt(path, 0, 0,
                   "demo '" + demo + "': " + std::to_string(o.rows) + " rows, but " + group +
                       "/obs/" + obs.front().key + " has " + std::to_string(obs.front().rows),
                   group + "/obs/" + o.key);
        }
        for (hsize_t c = 0; c < o.width; ++c)
            names.push_back(o.width == 1 ? o.key : o.key + "_" + std::to_string(c));
    }
    std::vector<int> columns;
    if (options.channels.empty()) {
        for (int c = 0; c < int(names.size()); ++c) columns.push_back(c);
    } else {
        columns = selectChannels(names, options.channels, path);
    }
    std::vector<std::string> picked;
    for (int c : columns) picked.push_back(names[std::size_t(c)]);
    if (channels.empty()) channels = picked;
    if (picked != channels)
        failAt(path, 0, 0, "demo '" + demo + "' has other observations than the first",
               group + "/obs");
    const Eigen::Index rows = Eigen::Index(obs.front().rows);
    Eigen::MatrixXd all(rows, Eigen::Index(names.size()));
    Eigen::Index at = 0;
    for (const Observation& o : obs) {
        for (hsize_t c = 0; c < o.width; ++c, ++at)
            for (Eigen::Index r = 0; r < rows; ++r)
                all(r, at) = o.values[std::size_t(r) * o.width + c];
    }
    Demonstration d;
    d.id = demo;
    d.source = path;
    d.time = Eigen::VectorXd::LinSpaced(rows, 0.0, double(rows - 1) / kRobomimicRate);
    d.values.resize(rows, Eigen::Index(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k)
        d.values.col(Eigen::Index(k)) = all.col(columns[k]);
    return d;
}

FileContents readInThisProcess(const fs::path& path, const ImportOptions& options) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become our messages, not stderr noise
    if (H5Fis_hdf5(path.c_str()) <= 0)
        failAt(path, 0, 0, "not an HDF5 file (or it cannot be read)");
    const Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file.ok()) failAt(path, 0, 0, "cannot open the HDF5 file");
    if (!hasChild(file.get(), "data"))
        failAt(path, 0, 0, "no 'data' group: not a robomimic file", "data");
    const Handle data(H5Gopen2(file.get(), "data", H5P_DEFAULT), H5Gclose);
    std::vector<std::string> demos = options.hdf5Filter.empty()
                                         ? childNames(data.get())
                                         : maskNames(file.get(), options.hdf5Filter, path);
    std::sort(demos.begin(), demos.end(), demoLess);
    if (demos.empty()) failAt(path, 0, 0, "no demonstrations under 'data'", "data");

    FileContents contents;
    contents.time = "sample index at 20 Hz";
    for (const std::string& demo : demos) {
        if (!hasChild(data.get(), demo))
            failAt(path, 0, 0, "the filter names a missing demo", "data/" + demo);
        Demonstration d = readDemo(file.get(), demo, options, path, contents.channels);
        auto where = [&](int, Diagnostic& diag) { diag.field = "data/" + demo; };
        auto describe = [&](int i) { return "sample " + std::to_string(i + 1); };
        if (checkDemoTime(d, where, describe, contents.problems))
            contents.demos.push_back(std::move(d));
    }
    return contents;
}

// The child's answer on the pipe, in this machine's byte order: a kind byte (kContents or
// kInputError), the contents or the error's diagnostic, then kEnd.
enum : char { kContents = 'C', kInputError = 'E', kEnd = '.' };

class PipeWriter {
public:
    explicit PipeWriter(int fd) : fd_(fd) {}
    void bytes(const void* data, std::size_t n) {
        const char* at = static_cast<const char*>(data);
        while (n > 0) {
            const ssize_t done = ::write(fd_, at, n);
            if (done < 0 && errno == EINTR) continue;
            if (done <= 0) ::_exit(3);  // the parent went away
            at += done;
            n -= std::size_t(done);
        }
    }
    void byte(char c) { bytes(&c, 1); }
    void size(std::uint64_t n) { bytes(&n, sizeof n); }
    void text(const std::string& s) { size(s.size()), bytes(s.data(), s.size()); }
    void texts(const std::vector<std::string>& list) {
        size(list.size());
        for (const std::string& s : list) text(s);
    }
    void diagnostic(const Diagnostic& d) {
        byte(d.severity == Severity::Error ? 'e' : 'w');
        const std::int32_t at[2] = {d.line, d.column};
        bytes(at, sizeof at);
        text(d.field), text(d.message);
    }

private:
    int fd_;
};

// Reads what PipeWriter wrote; throws Truncated when the child ended before it finished.
class PipeReader {
public:
    struct Truncated {};
    PipeReader(int fd, const fs::path& path) : fd_(fd), path_(path) {}
    void bytes(void* data, std::size_t n) {
        char* at = static_cast<char*>(data);
        while (n > 0) {
            const ssize_t done = ::read(fd_, at, n);
            if (done < 0 && errno == EINTR) continue;
            if (done <= 0) throw Truncated{};
            at += done;
            n -= std::size_t(done);
        }
    }
    char byte() {
        char c = 0;
        bytes(&c, 1);
        return c;
    }
    std::uint64_t size(std::uint64_t most) {
        std::uint64_t n = 0;
        bytes(&n, sizeof n);
        if (n > most) throw Truncated{};
        return n;
    }
    std::string text() {
        std::string s(size(1u << 20), '\0');
        bytes(s.data(), s.size());
        return s;
    }
    std::vector<std::string> texts() {
        std::vector<std::string> list(size(1u << 24));
        for (std::string& s : list) s = text();
        return list;
    }
    Diagnostic diagnostic() {
        Diagnostic d;
        d.severity = byte() == 'e' ? Severity::Error : Severity::Warning;
        d.file = path_;
        std::int32_t at[2] = {0, 0};
        bytes(at, sizeof at);
        d.line = at[0], d.column = at[1];
        d.field = text(), d.message = text();
        return d;
    }

private:
    int fd_;
    fs::path path_;
};

void sendContents(PipeWriter& out, const FileContents& c) {
    out.byte(kContents);
    out.texts(c.channels), out.text(c.time), out.texts(c.ignored);
    out.size(c.problems.size());
    for (const Diagnostic& d : c.problems) out.diagnostic(d);
    out.size(c.demos.size());
    for (const Demonstration& d : c.demos) {
        out.text(d.id);
        out.size(std::uint64_t(d.values.rows())), out.size(std::uint64_t(d.values.cols()));
        out.bytes(d.time.data(), sizeof(double) * std::size_t(d.time.size()));
        out.bytes(d.values.data(), sizeof(double) * std::size_t(d.values.size()));
    }
}

FileContents receiveContents(PipeReader& in, const fs::path& path) {
    FileContents c;
    c.channels = in.texts(), c.time = in.text(), c.ignored = in.texts();
    c.problems.resize(in.size(1u << 24));
    for (Diagnostic& d : c.problems) d = in.diagnostic();
    c.demos.resize(in.size(1u << 24));
    for (Demonstration& d : c.demos) {
        d.id = in.text();
        d.source = path;
        const auto rows = Eigen::Index(in.size(1u << 31));
        const auto cols = Eigen::Index(in.size(1u << 20));
        d.time.resize(rows);
        d.values.resize(rows, cols);
        in.bytes(d.time.data(), sizeof(double) * std::size_t(rows));
        in.bytes(d.values.data(), sizeof(double) * std::size_t(rows * cols));
    }
    return c;
}

// The child: reads the file, answers on `fd`, and ends without the parent's atexit handlers.
[[noreturn]] void readInChild(int fd, const fs::path& path, const ImportOptions& options) {
    PipeWriter out(fd);
    try {
        sendContents(out, readInThisProcess(path, options));
    } catch (const InputError& e) {
        out.byte(kInputError);
        out.diagnostic(e.diagnostic());
    } catch (...) {
        ::_exit(4);
    }
    out.byte(kEnd);
    ::_exit(0);
}

std::string howItEnded(int status) {
    if (WIFSIGNALED(status))
        return "signal " + std::to_string(WTERMSIG(status)) + ", " + strsignal(WTERMSIG(status));
    return "exit code " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

FileContents readHdf5File(const fs::path& path, const ImportOptions& options) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        failAt(path, 0, 0, std::string("cannot start the HDF5 reader: ") + std::strerror(errno));
    const pid_t child = ::fork();
    if (child == 0) {
        ::close(fds[0]);
        readInChild(fds[1], path, options);
    }
    ::close(fds[1]);
    if (child < 0) {
        ::close(fds[0]);
        failAt(path, 0, 0, std::string("cannot start the HDF5 reader: ") + std::strerror(errno));
    }
    // Closing the pipe ends a child still writing (SIGPIPE); its status says how it ended.
    const auto reap = [&] {
        ::close(fds[0]);
        int status = 0;
        while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
        }
        return status;
    };
    PipeReader in(fds[0], path);
    std::optional<FileContents> contents;
    std::optional<Diagnostic> refused;
    try {
        const char kind = in.byte();
        if (kind == kContents) contents = receiveContents(in, path);
        if (kind == kInputError) refused = in.diagnostic();
        if (in.byte() != kEnd) throw PipeReader::Truncated{};
    } catch (const PipeReader::Truncated&) {
        contents.reset(), refused.reset();
    } catch (...) {
        reap();
        throw;
    }
    const int status = reap();
    if (refused) throw InputError(*refused);
    if (!contents || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        failAt(path, 0, 0,
               "the HDF5 reader stopped before it finished (" + howItEnded(status) +
                   "): the file is damaged, or libhdf5 cannot read it");
    return std::move(*contents);
}

}  // namespace sb
