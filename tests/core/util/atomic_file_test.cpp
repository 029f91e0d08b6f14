// Tests of writeFileAtomically: replacement, backup, simulated crash, refused folders.
#include "core/util/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tests/core/project/test_folder.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using test::countEntries;
using test::readText;
using test::TestFolder;
using test::writeText;

struct SimulatedCrash {};

TEST(AtomicFile, WritesNewFileWithoutBackupOrTempLeft) {
    TestFolder dir;
    writeFileAtomically(dir / "a.json", "{\"x\": 1}\n");
    EXPECT_EQ(readText(dir / "a.json"), "{\"x\": 1}\n");
    EXPECT_FALSE(fs::exists(dir / "a.json.bak"));
    EXPECT_EQ(countEntries(dir.path()), 1);
}

TEST(AtomicFile, KeepsPreviousVersionAsBak) {
    TestFolder dir;
    writeFileAtomically(dir / "a.json", "first");
    writeFileAtomically(dir / "a.json", "second");
    EXPECT_EQ(readText(dir / "a.json"), "second");
    EXPECT_EQ(readText(dir / "a.json.bak"), "first");
    writeFileAtomically(dir / "a.json", "third");
    EXPECT_EQ(readText(dir / "a.json.bak"), "second");
    EXPECT_EQ(countEntries(dir.path()), 2);
}

TEST(AtomicFile, NoBackupWhenDisabled) {
    TestFolder dir;
    writeText(dir / "a.json", "old");
    AtomicWriteOptions options;
    options.keepBackup = false;
    writeFileAtomically(dir / "a.json", "new", options);
    EXPECT_EQ(readText(dir / "a.json"), "new");
    EXPECT_FALSE(fs::exists(dir / "a.json.bak"));
}

TEST(AtomicFile, CrashMidWriteLeavesOriginalAndNoTempFile) {
    TestFolder dir;
    writeText(dir / "a.json", "original");
    writeText(dir / "a.json.bak", "older");
    AtomicWriteOptions options;
    bool called = false;
    options.afterPartialWrite = [&] {
        called = true;
        throw SimulatedCrash{};
    };
    const std::string big(100000, 'x');
    EXPECT_THROW(writeFileAtomically(dir / "a.json", big, options), SimulatedCrash);
    EXPECT_TRUE(called);
    EXPECT_EQ(readText(dir / "a.json"), "original");
    EXPECT_EQ(readText(dir / "a.json.bak"), "older");
    EXPECT_EQ(countEntries(dir.path()), 2);
}

TEST(AtomicFile, KeepsPermissionsOfTheReplacedFile) {
    TestFolder dir;
    writeText(dir / "a.json", "old");
    fs::permissions(dir / "a.json", fs::perms::owner_read | fs::perms::owner_write);
    writeFileAtomically(dir / "a.json", "new");
    EXPECT_EQ(fs::status(dir / "a.json").permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write);
}

// Root writes into a read-only folder anyway, so it gets a folder no one can create files in.
fs::path unwritableFolder(const TestFolder& dir) {
    const fs::path ro = dir / "readonly";
    fs::create_directories(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    if (::access(ro.c_str(), W_OK) == 0) return "/proc";
    return ro;
}

TEST(AtomicFile, UnwritableFolderThrowsNamingFileAndReason) {
    TestFolder dir;
    const fs::path target = unwritableFolder(dir) / "project.json";
    try {
        writeFileAtomically(target, "data");
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(target.string()), std::string::npos) << what;
        EXPECT_TRUE(what.find("Permission denied") != std::string::npos ||
                    what.find("No such file") != std::string::npos)
            << what;
    }
    EXPECT_FALSE(fs::exists(target));
}

TEST(AtomicFile, MissingFolderThrows) {
    TestFolder dir;
    const fs::path target = dir / "no" / "such" / "project.json";
    EXPECT_THROW(writeFileAtomically(target, "data"), std::runtime_error);
    EXPECT_EQ(countEntries(dir.path()), 0);
}

TEST(AtomicFile, TargetThatIsAFolderThrowsAndLeavesNoTemp) {
    TestFolder dir;
    fs::create_directories(dir / "taken");
    EXPECT_THROW(writeFileAtomically(dir / "taken", "data"), std::runtime_error);
    EXPECT_TRUE(fs::is_directory(dir / "taken"));
    EXPECT_EQ(countEntries(dir.path()), 1);
}

}  // namespace
}  // namespace sb
