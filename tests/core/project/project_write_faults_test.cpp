// Saving a project when the disk refuses: the file size limit hit (write fails with EFBIG, as
// with a full disk), a folder that became read-only, a folder that vanished. Each gets an error
// naming the file and the cause; the project already on disk stays as it was, and no temp file
// is left behind.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/project/project.h"
#include "tests/core/project/test_folder.h"
#include "tests/support/child_process.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

// A project of `labels` labels: a few hundred bytes each.
Project projectWith(int labels, const fs::path& dir) {
    Project p;
    p.datasetSource = dir / "data";
    for (int i = 0; i < labels; ++i) {
        SkillLabel label;
        label.skillId = i;
        label.text = "pick(left cupboard)";
        p.labels.push_back(labelToJson(label));
    }
    return p;
}

// The error text of a save, or "saved".
std::string saveError(const Project& project, const fs::path& file) {
    try {
        saveProject(project, file);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "saved";
}

class ProjectWriteFaults : public testing::Test {
protected:
    void SetUp() override {
        saveProject(projectWith(3, dir.path()), file);
        before = test::readText(file);
    }
    void expectOriginalKept() const {
        EXPECT_EQ(test::readText(file), before);
        EXPECT_EQ(test::tempFilesIn(dir.path()), std::vector<fs::path>{});
    }
    test::TestFolder dir;
    fs::path file = dir / "kitchen.sbproj";
    std::string before;
};

TEST_F(ProjectWriteFaults, AFileSizeLimitNamesTheFileAndKeepsTheOldProject) {
    const Project big = projectWith(400, dir.path());
    const std::string error = test::inChild([&] {
        ::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG instead of killing us
        const rlimit limit{16384, 16384};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        return saveError(big, file);
    });
    EXPECT_NE(error.find(file.string()), std::string::npos) << error;
    EXPECT_NE(error.find("File too large"), std::string::npos) << error;
    expectOriginalKept();
    EXPECT_EQ(saveError(big, file), "saved");  // without the limit it fits
}

TEST_F(ProjectWriteFaults, AReadOnlyFolderNamesTheFileAndKeepsTheOldProject) {
    fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec |
                                    fs::perms::group_read | fs::perms::group_exec |
                                    fs::perms::others_read | fs::perms::others_exec);
    const std::string error = test::inChild([&] {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0))
            return std::string("cannot drop root");  // root writes into read-only folders
        return saveError(projectWith(5, dir.path()), file);
    });
    fs::permissions(dir.path(), fs::perms::owner_all);
    EXPECT_NE(error.find(file.string()), std::string::npos) << error;
    EXPECT_NE(error.find("Permission denied"), std::string::npos) << error;
    expectOriginalKept();
}

TEST_F(ProjectWriteFaults, AVanishedFolderNamesTheFile) {
    const fs::path gone = dir / "usb-stick" / "kitchen.sbproj";
    fs::create_directories(gone.parent_path());
    saveProject(projectWith(3, dir.path()), gone);
    fs::remove_all(gone.parent_path());  // unplugged
    const std::string error = saveError(projectWith(5, dir.path()), gone);
    EXPECT_NE(error.find(gone.string()), std::string::npos) << error;
    EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
    expectOriginalKept();
}

}  // namespace
}  // namespace sb
