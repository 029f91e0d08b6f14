// A real one-node Slurm cluster for the tests: munged, slurmctld and slurmd on 127.0.0.1, run as
// root from a slurm.conf generated in a temp folder (free ports, no cgroups, no accounting), and
// stopped by their pid files at the end. SLURM_CONF points sbatch, squeue and scancel at it (and,
// through the environment sbatch passes on, the tasks).
#pragma once

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/util/program.h"
#include "tests/support/temp_dir.h"

namespace sb::test {

// A port nobody listens on now (the kernel's pick for a socket bound to port 0).
inline int freePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t size = sizeof address;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&address), size) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) != 0)
        throw std::runtime_error("no free port");
    ::close(fd);
    return ntohs(address.sin_port);
}

class SlurmCluster {
public:
    SlurmCluster() {
        if (::geteuid() != 0) throw std::runtime_error(
            "the Slurm test cluster runs as root (slurmd starts tasks as their user); run the "
            "tests as root, as CI does");
        const std::filesystem::path d = dir_.path();
        std::filesystem::create_directories(d / "munge");
        std::filesystem::permissions(d / "munge", std::filesystem::perms::owner_all);
        writeFile(d / "munge" / "munge.key", std::string(1024, 'k') + std::to_string(::getpid()));
        std::filesystem::permissions(d / "munge" / "munge.key", std::filesystem::perms::owner_read);
        run({"munged", "--force", "--socket=" + (d / "munge/socket").string(),
             "--key-file=" + (d / "munge/munge.key").string(),
             "--log-file=" + (d / "munge/munged.log").string(),
             "--pid-file=" + (d / "munge/munged.pid").string(),
             "--seed-file=" + (d / "munge/munged.seed").string()});
        writeFile(conf(), config(d));
        ::setenv("SLURM_CONF", conf().c_str(), 1);
        run({"slurmctld", "-f", conf().string()});
        run({"slurmd", "-f", conf().string()});
        waitForIdleNode();
    }
    ~SlurmCluster() {
        const std::filesystem::path d = dir_.path();
        // No task of a test outlives it (they would write into a removed folder).
        (void)runProgram({"scancel", "--user=root", "--full"});
        for (const char* pid : {"slurmd.pid", "slurmctld.pid", "munge/munged.pid"}) stop(d / pid);
        ::unsetenv("SLURM_CONF");
    }
    SlurmCluster(const SlurmCluster&) = delete;
    SlurmCluster& operator=(const SlurmCluster&) = delete;

    std::filesystem::path conf() const { return dir_.path() / "slurm.conf"; }

private:
    static std::string hostname() {
        char name[256] = {};
        ::gethostname(name, sizeof name - 1);
        const std::string full(name);
        return full.substr(0, full.find('.'));
    }

    std::string config(const std::filesystem::path& d) const {
        const std::string host = hostname();
        const std::string s = d.string();
        return "ClusterName=skillbench-test\n"
               "SlurmctldHost=" + host + "(127.0.0.1)\n"
               "SlurmctldPort=" + std::to_string(freePort()) + "\n"
               "SlurmdPort=" + std::to_string(freePort()) + "\n"
               "AuthType=auth/munge\nCredType=cred/munge\n"
               "AuthInfo=socket=" + s + "/munge/socket\n"
               "SlurmUser=root\nSlurmdUser=root\n"
               "StateSaveLocation=" + s + "/state\nSlurmdSpoolDir=" + s + "/spool\n"
               "SlurmctldPidFile=" + s + "/slurmctld.pid\nSlurmdPidFile=" + s + "/slurmd.pid\n"
               "SlurmctldLogFile=" + s + "/slurmctld.log\nSlurmdLogFile=" + s + "/slurmd.log\n"
               "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
               "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
               "SchedulerType=sched/backfill\nSelectType=select/cons_tres\n"
               "SelectTypeParameters=CR_Core\nMpiDefault=none\nReturnToService=2\n"
               // Start tasks as soon as a CPU is free: the tests measure our start-up, not this.
               "SchedulerParameters=sched_min_interval=100000,batch_sched_delay=0\n"
               "NodeName=" + host + " NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\n"
               "PartitionName=debug Nodes=" + host + " Default=YES MaxTime=INFINITE State=UP\n";
    }

    static void run(const std::vector<std::string>& argv) {
        const ProgramRun r = runProgram(argv);
        if (!r.ok()) throw std::runtime_error(argv[0] + " did not start: " + r.message());
    }

    void waitForIdleNode() const {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        std::string last;
        while (std::chrono::steady_clock::now() < deadline) {
            const ProgramRun r = runProgram({"sinfo", "--noheader", "--format=%T"});
            last = r.message();
            if (r.ok() && last == "idle") return;
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
        }
        throw std::runtime_error("the test cluster's node never became idle (sinfo: " + last +
                                 "); logs in " + dir_.path().string());
    }

    static void stop(const std::filesystem::path& pidFile) {
        const std::string text = readFile(pidFile);
        const pid_t pid = pid_t(std::atoi(text.c_str()));
        if (pid <= 0) return;
        ::kill(pid, SIGTERM);
        for (int i = 0; i < 100 && ::kill(pid, 0) == 0; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        ::kill(pid, SIGKILL);
    }

    TempDir dir_;
};

}  // namespace sb::test
