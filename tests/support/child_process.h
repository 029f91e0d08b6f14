// Tests that need a process of their own: running a function in a child (with its own limits or
// user) and getting its answer back, and killing a writer at random moments: a child saves
// versions 0, 1, 2, ... of a file in a loop and is sent SIGKILL after a random delay; the parent
// then learns which versions it finished, so a test can check the file is exactly the last
// finished one or the next.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace sb::test {

// Forks with a pipe from the child to the parent. Returns the pid (0 in the child); `fd` is then
// the child's write end in the child and the parent's read end in the parent.
inline pid_t forkWithPipe(int& fd) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    ::close(pid == 0 ? fds[0] : fds[1]);
    fd = pid == 0 ? fds[1] : fds[0];
    return pid;
}

// Runs fn in a forked child and returns the text it returned; what the child changes (resource
// limits, its user, signal handlers) stays in the child.
inline std::string inChild(const std::function<std::string()>& fn) {
    int fd = -1;
    const pid_t pid = forkWithPipe(fd);
    if (pid == 0) {
        std::string answer;
        try {
            answer = fn();
        } catch (const std::exception& e) {
            answer = std::string("uncaught: ") + e.what();
        }
        const bool sent = ::write(fd, answer.data(), answer.size()) == ssize_t(answer.size());
        ::_exit(sent ? 0 : 4);
    }
    std::string answer;
    char buffer[4096];
    for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) answer.append(buffer, size_t(n));
    ::close(fd);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error("the child died (status " + std::to_string(status) + ")");
    return answer;
}

// What one kill left: the last version the child finished saving (first - 1 when none).
struct Killed {
    long lastSaved = -1;
};

// Forks; the child calls save(first), save(first + 1), ... and reports each finished version
// through a pipe. The parent kills it with SIGKILL after `delay` and reaps it. Throws when the
// child died of anything but the kill (a save that threw, a sanitizer report).
inline Killed killWriterAfter(long first, std::chrono::microseconds delay,
                              const std::function<void(long)>& save) {
    int fd = -1;
    const pid_t pid = forkWithPipe(fd);
    if (pid == 0) {
        try {
            for (long v = first;; ++v) {
                save(v);
                if (::write(fd, &v, sizeof v) != sizeof v) ::_exit(4);
            }
        } catch (...) {
            ::_exit(3);
        }
    }
    std::this_thread::sleep_for(delay);
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    Killed killed{first - 1};
    long v = 0;
    while (::read(fd, &v, sizeof v) == sizeof v) killed.lastSaved = v;
    ::close(fd);
    if (!WIFSIGNALED(status) || WTERMSIG(status) != SIGKILL)
        throw std::runtime_error("the writer died on its own (status " + std::to_string(status) +
                                 ") after saving version " + std::to_string(killed.lastSaved));
    return killed;
}

// Random delays up to a few saves long, so kills land in every phase of a save (writing the
// temp file, fsync, the backup, the rename) and between saves.
inline std::vector<std::chrono::microseconds> killDelays(int kills,
                                                         std::chrono::microseconds oneSave,
                                                         std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<long> us(0, std::max<long>(200, 3 * long(oneSave.count())));
    std::vector<std::chrono::microseconds> delays;
    for (int i = 0; i < kills; ++i) delays.emplace_back(us(rng));
    return delays;
}

// Temp files ("*.tmp-*") left in `dir` and its subfolders.
inline std::vector<std::filesystem::path> tempFilesIn(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> found;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.path().filename().string().find(".tmp-") != std::string::npos)
            found.push_back(e.path());
    return found;
}

}  // namespace sb::test
