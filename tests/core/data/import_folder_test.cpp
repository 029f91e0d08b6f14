// Folder imports: good files load, every skipped file is reported with its reason.
#include <gtest/gtest.h>

#include <unistd.h>

#include "core/data/importer.h"
#include "data_test_util.h"

namespace sb {
namespace {

using test::errorText;
using test::TempDir;

const std::string kGood = "t,x,y\n0,1,2\n1,2,3\n";

TEST(ImportFolder, MissingPathAndEmptyFolder) {
    TempDir dir;
    EXPECT_EQ(errorText([&] { importDataset(dir / "nowhere"); }),
              (dir / "nowhere").string() + ": error: no such file or folder");
    dir.write("readme.txt", "not a demo folder file");
    EXPECT_EQ(errorText([&] { importDataset(dir.path()); }),
              dir.path().string() + ": error: folder has no .csv, .tsv, .json or .hdf5 files");
}

TEST(ImportFolder, BadFilesAreSkippedAndReported) {
    TempDir dir;
    dir.write("a.csv", kGood);
    dir.write("b.csv", "t,x,y\n0,1,2\n1,oops,3\n");
    dir.write("c.csv", kGood);
    dir.write("d.json", "{broken");
    const ImportResult r = importDataset(dir.path());
    ASSERT_EQ(r.dataset.demos.size(), 2u);
    EXPECT_EQ(r.dataset.demos[0].id, "a");
    EXPECT_EQ(r.dataset.demos[1].id, "c");
    EXPECT_TRUE(r.hasErrors());
    ASSERT_EQ(r.problems.size(), 2u);
    EXPECT_EQ(r.problems[0].text(),
              (dir / "b.csv").string() + ":3:3: error: non-numeric cell 'oops' (column 'x')");
    EXPECT_EQ(r.problems[1].file, dir / "d.json");
    EXPECT_EQ(r.problems[1].line, 1);
}

// The kitchen demonstrator writes labels.json (ground truth) beside its demos.
TEST(ImportFolder, GroundTruthFileBesideDemosIsNotADemo) {
    TempDir dir;
    dir.write("demo_000.csv", kGood);
    dir.write("labels.json", R"js({"demo_000": "pick(left cupboard)"})js");
    const ImportResult r = importDataset(dir.path());
    ASSERT_EQ(r.dataset.demos.size(), 1u);
    EXPECT_TRUE(r.problems.empty());
}

// Progress counts files in the order they are read; a stop request ends the import between two
// files with nothing loaded.
TEST(ImportFolder, ProgressPerFileAndStopBetweenFiles) {
    TempDir dir;
    for (const char* name : {"a.csv", "b.csv", "c.csv"}) dir.write(name, kGood);
    std::vector<std::pair<std::size_t, std::size_t>> seen;
    const ImportResult all =
        importDataset(dir.path(), {},
                      [&](std::size_t read, std::size_t files) { seen.emplace_back(read, files); });
    EXPECT_FALSE(all.cancelled);
    EXPECT_EQ(all.dataset.demos.size(), 3u);
    const std::vector<std::pair<std::size_t, std::size_t>> expected{{1, 3}, {2, 3}, {3, 3}};
    EXPECT_EQ(seen, expected);

    std::stop_source stop;
    const ImportResult cut = importDataset(
        dir.path(), {},
        [&](std::size_t read, std::size_t) {
            if (read == 2) stop.request_stop();
        },
        stop.get_token());
    EXPECT_TRUE(cut.cancelled);
    EXPECT_TRUE(cut.dataset.demos.empty());
    EXPECT_EQ(cut.dataset.source, dir.path());
}

TEST(ImportFolder, UnreadableFileGivesErrnoText) {
    TempDir dir;
    dir.write("a.csv", kGood);
    std::filesystem::create_symlink(dir / "gone.csv", dir / "link.csv");  // dangling
    const ImportResult r = importDataset(dir.path());
    ASSERT_EQ(r.dataset.demos.size(), 1u);
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems[0].text(),
              (dir / "link.csv").string() + ": error: cannot open file: No such file or directory");
    if (::geteuid() != 0) {  // root reads anything
        const auto locked = dir.write("locked.csv", kGood);
        std::filesystem::permissions(locked, std::filesystem::perms::none);
        EXPECT_EQ(errorText([&] { importDataset(locked); }),
                  locked.string() + ": error: cannot open file: Permission denied");
    }
}

TEST(ImportFolder, ChannelsDifferingFromFirstFileAreNamed) {
    TempDir dir;
    dir.write("a.csv", kGood);
    dir.write("b.csv", "t,x,z,w\n0,1,2,3\n1,2,3,4\n");
    dir.write("c.csv", "t,y,x\n0,20,10\n1,30,20\n");  // same set, other order: reordered
    const ImportResult r = importDataset(dir.path());
    ASSERT_EQ(r.dataset.demos.size(), 2u);
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems[0].text(), (dir / "b.csv").string() +
                                        ": error: channels differ from the first file a.csv: "
                                        "missing y; extra z, w");
    const Demonstration& c = r.dataset.demos[1];
    EXPECT_EQ(c.id, "c");
    EXPECT_DOUBLE_EQ(c.values(1, 0), 20.0);  // x
    EXPECT_DOUBLE_EQ(c.values(1, 1), 30.0);  // y
}

TEST(ImportFolder, FirstGoodFileFixesChannels) {
    TempDir dir;
    dir.write("a.csv", "t,q\n0,1\n");  // too short: skipped, so it does not set the channels
    dir.write("b.csv", kGood);
    const ImportResult r = importDataset(dir.path());
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(r.problems.size(), 1u);
}

TEST(ImportFolder, DuplicateIdIsAnErrorForTheLaterOne) {
    TempDir dir;
    dir.write("a.csv", kGood);
    const auto json = dir.write("b.json",
                                R"({"channels": ["x", "y"], "demonstrations": [
            {"id": "a", "time": [0, 1], "values": [[0, 0], [1, 1]]},
            {"id": "b2", "time": [0, 1], "values": [[0, 0], [1, 1]]}]})");
    const ImportResult r = importDataset(dir.path());
    ASSERT_EQ(r.dataset.demos.size(), 2u);
    EXPECT_EQ(r.dataset.demos[1].id, "b2");
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems[0].text(), json.string() + ": error: duplicate demo id 'a' (first in " +
                                        (dir / "a.csv").string() + "); this one is skipped");
}

TEST(ImportFolder, NothingUsableSummarizesEveryFile) {
    TempDir dir;
    dir.write("a.csv", "t,x\n0,1\n1,\n");
    dir.write("b.csv", "t,x\n0,1\n0,2\n");
    const Diagnostic d = test::errorOf([&] { importDataset(dir.path()); });
    EXPECT_EQ(d.file, dir.path());
    const std::string text = d.text();
    EXPECT_NE(text.find("no usable demonstration in 2 file(s):"), std::string::npos) << text;
    EXPECT_NE(text.find((dir / "a.csv").string() + ":3:3: error: empty cell"), std::string::npos)
        << text;
    EXPECT_NE(text.find((dir / "b.csv").string() + ":3:1: error: repeated time"), std::string::npos)
        << text;
}

TEST(ImportFolder, BadResampleOption) {
    TempDir dir;
    const auto file = dir.write("a.csv", kGood);
    ImportOptions o;
    o.resample = 1;
    EXPECT_EQ(errorText([&] { importDataset(file, o); }),
              file.string() + ": error: resample must be 0 (keep samples) or at least 2, not 1");
}

}  // namespace
}  // namespace sb
