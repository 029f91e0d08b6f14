// Atomic file replacement with POSIX calls: temp file, fsync, backup, rename, fsync the folder.
#include "core/util/atomic_file.h"
#include "core/util/diagnostic.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace sb {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& file, const std::string& what, int err) {
    throw Error("cannot save " + file.string() + ": " + what + ": " +
                             std::strerror(err));
}

// Owns the temp file until it has been renamed: closes and removes it on every other path out.
class TempFile {
public:
    explicit TempFile(const fs::path& target) : target_(target) {
        static std::atomic<unsigned> counter{0};
        const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
        for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
            // Hidden, and named after the target, so a leftover from a killed process is
            // recognizable; pid + counter make it unique among concurrent writers.
            std::string name = ".";
            name += target.filename().string();
            name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
            path_ = dir / name;
            fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
            if (fd_ < 0 && errno != EEXIST) {
                fail(target, "creating a temp file in " + dir.string(), errno);
            }
        }
        if (fd_ < 0) fail(target, "no free temp file name in " + dir.string(), EEXIST);
    }
    ~TempFile() {
        if (fd_ >= 0) ::close(fd_);
        if (!renamed_) ::unlink(path_.c_str());
    }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;

    void write(std::string_view data) {
        while (!data.empty()) {
            const ssize_t n = ::write(fd_, data.data(), data.size());
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) fail(target_, "writing " + path_.string(), errno);
            data.remove_prefix(static_cast<size_t>(n));
        }
    }
    // A new file would otherwise get default permissions, silently changing the user's choice.
    void copyModeFrom(const fs::path& original) {
        struct stat st {};
        if (::stat(original.c_str(), &st) == 0) ::fchmod(fd_, st.st_mode & 07777);
    }
    void syncAndClose() {
        if (::fsync(fd_) != 0) fail(target_, "syncing " + path_.string(), errno);
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) fail(target_, "closing " + path_.string(), errno);
    }
    void renameOverTarget() {
        if (::rename(path_.c_str(), target_.c_str()) != 0) {
            fail(target_, "renaming " + path_.string(), errno);
        }
        renamed_ = true;
    }

private:
    fs::path target_;
    fs::path path_;
    int fd_ = -1;
    bool renamed_ = false;
};

void backUp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) fail(file, "reading the previous version for " + file.string() + ".bak", errno);
    const std::string previous((std::istreambuf_iterator<char>(in)), {});
    AtomicWriteOptions noBackup;
    noBackup.keepBackup = false;
    writeFileAtomically(fs::path(file.string() + ".bak"), previous, noBackup);
}

// A writer killed mid-save (SIGKILL, power loss) leaves its temp file behind. The next save into
// the folder removes every temp file whose writer no longer runs (its pid is in the name), and
// leaves those of live writers, this process's included, alone.
void removeStaleTemps(const fs::path& file) {
    const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const size_t at = name.rfind(".tmp-");
        if (name.empty() || name[0] != '.' || at == std::string::npos) continue;
        char* rest = nullptr;
        const long pid = std::strtol(name.c_str() + at + 5, &rest, 10);
        if (pid <= 0 || *rest != '-' || pid == long(::getpid())) continue;
        if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to ask
        std::error_code ignored;
        fs::remove(it->path(), ignored);
    }
}

// After the rename the new data is in place; this only makes the rename itself durable, so a
// folder that cannot be synced (some network file systems) is not reported as a failed save.
void syncFolder(const fs::path& file) {
    const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

}  // namespace

void writeFileAtomically(const fs::path& file, std::string_view data,
                         const AtomicWriteOptions& options) {
    TempFile temp(file);
    std::error_code ec;
    const bool exists = fs::is_regular_file(file, ec);
    if (exists) temp.copyModeFrom(file);
    const size_t half = data.size() / 2;
    temp.write(data.substr(0, half));
    if (options.afterPartialWrite) options.afterPartialWrite();
    temp.write(data.substr(half));
    temp.syncAndClose();
    if (exists && options.keepBackup) backUp(file);
    temp.renameOverTarget();
    syncFolder(file);
    removeStaleTemps(file);
}

}  // namespace sb
