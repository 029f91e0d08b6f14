// CSV formats that must import: folders, id column, delimiters, quoting, \r\n.
#include <gtest/gtest.h>

#include "core/data/importer.h"
#include "data_test_util.h"

namespace sb {
namespace {

using test::TempDir;

TEST(CsvImport, FolderOneDemoPerFileNaturalOrder) {
    TempDir dir;
    dir.write("demo_10.csv", "t,x,y\n0,1,2\n0.5,2,3\n1.5,3,5\n");
    dir.write("demo_2.csv", "t,x,y\n10,0,0\n12,1,-1\n");
    dir.write("notes.md", "ignored");
    const ImportResult r = importDataset(dir.path());
    EXPECT_TRUE(r.problems.empty());
    ASSERT_EQ(r.dataset.demos.size(), 2u);
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"x", "y"}));
    const Demonstration& a = r.dataset.demos[0];
    const Demonstration& b = r.dataset.demos[1];
    EXPECT_EQ(a.id, "demo_2");
    EXPECT_EQ(b.id, "demo_10");
    EXPECT_DOUBLE_EQ(a.startTime, 10.0);
    EXPECT_DOUBLE_EQ(a.duration, 2.0);
    EXPECT_EQ(b.samples(), 3);
    EXPECT_DOUBLE_EQ(b.time[0], 0.0);
    EXPECT_DOUBLE_EQ(b.time[1], 0.5 / 1.5);
    EXPECT_DOUBLE_EQ(b.time[2], 1.0);
    EXPECT_DOUBLE_EQ(b.values(2, 1), 5.0);
    EXPECT_EQ(b.source, dir / "demo_10.csv");
    ASSERT_NE(r.dataset.find("demo_2"), nullptr);
    EXPECT_EQ(r.dataset.find("nope"), nullptr);
}

TEST(CsvImport, TabAndSemicolonDelimiters) {
    TempDir dir;
    const auto tab = dir.write("tab.tsv", "time\ta\tb\n0\t1.5\t2\n1\t2.5\t3\n");
    const auto semi = dir.write("semi.csv", "time;a;b\n0;1.5;2\n2;2.5;-3e2\n");
    for (const auto& file : {tab, semi}) {
        const ImportResult r = importDataset(file);
        ASSERT_EQ(r.dataset.demos.size(), 1u) << file;
        EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"a", "b"}));
        EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(1, 0), 2.5);
    }
    EXPECT_DOUBLE_EQ(importDataset(semi).dataset.demos[0].values(1, 1), -300.0);
}

TEST(CsvImport, QuotedHeadersWhitespaceCrLfAndBom) {
    TempDir dir;
    const auto file = dir.write("q.csv",
                                "\xEF\xBB\xBF\"Stamp\" , \"p_x\",  p_y \r\n"
                                " 1 , \"0.25\" ,+3\r\n"
                                "2,0.5,4\r\n\r\n");
    const ImportResult r = importDataset(file);
    ASSERT_EQ(r.dataset.demos.size(), 1u);
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"p_x", "p_y"}));
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(0, 0), 0.25);
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(0, 1), 3.0);
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].startTime, 1.0);
}

TEST(CsvImport, TimeColumnDetectionFallbackAndOverride) {
    TempDir dir;
    // "TIMESTAMP" is found in any case and position; without a time name, the first column.
    const auto named = dir.write("named.csv", "x,TIMESTAMP\n5,100\n6,101\n");
    const auto first = dir.write("first.csv", "sec,x\n3,5\n4,6\n");
    const ImportResult a = importDataset(named);
    EXPECT_EQ(a.dataset.channels, (std::vector<std::string>{"x"}));
    EXPECT_DOUBLE_EQ(a.dataset.demos[0].startTime, 100.0);
    const ImportResult b = importDataset(first);
    EXPECT_EQ(b.dataset.channels, (std::vector<std::string>{"x"}));
    EXPECT_DOUBLE_EQ(b.dataset.demos[0].startTime, 3.0);
    ImportOptions o;
    o.timeColumn = "x";
    const ImportResult c = importDataset(first, o);
    EXPECT_EQ(c.dataset.channels, (std::vector<std::string>{"sec"}));
    EXPECT_DOUBLE_EQ(c.dataset.demos[0].duration, 1.0);
}

TEST(CsvImport, ChannelsOptionPicksAndOrders) {
    TempDir dir;
    const auto file = dir.write("d.csv", "t,a,b,c\n0,1,2,3\n1,4,5,6\n");
    ImportOptions o;
    o.channels = {"c", "a"};
    const ImportResult r = importDataset(file, o);
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"c", "a"}));
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(1, 0), 6.0);
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(1, 1), 4.0);
    EXPECT_EQ(r.dataset.options.channels, o.channels);
}

TEST(CsvImport, StringColumnLeftOutByDefault) {
    TempDir dir;
    const auto file = dir.write("d.csv", "t,x,frame_id\n0,1,base\n1,2,base\n");
    const ImportResult r = importDataset(file);
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"x"}));
}

TEST(CsvImport, DemoColumnSplitsKeepingFirstAppearanceAndFileOrder) {
    TempDir dir;
    const auto file = dir.write("all.csv",
                                "demo,t,x\n"
                                "b,0,1\n"
                                "a,5,10\n"
                                "b,1,2\n"
                                "a,6,11\n"
                                "b,2,3\n");
    ImportOptions o;
    o.demoColumn = "demo";
    const ImportResult r = importDataset(file, o);
    EXPECT_TRUE(r.problems.empty());
    ASSERT_EQ(r.dataset.demos.size(), 2u);
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"x"}));
    EXPECT_EQ(r.dataset.demos[0].id, "b");
    EXPECT_EQ(r.dataset.demos[1].id, "a");
    EXPECT_EQ(r.dataset.demos[0].samples(), 3);
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(2, 0), 3.0);
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].startTime, 5.0);
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].values(1, 0), 11.0);
}

TEST(CsvImport, QuotedCellsMayHoldTheDelimiterAndQuotes) {
    TempDir dir;
    const auto file = dir.write("all.csv",
                                "skill,t,x\n"
                                "\"pick, left\",0,1\n"
                                "\"say \"\"hi\"\"\",0,5\n"
                                "\"pick, left\",1,2\n"
                                "\"say \"\"hi\"\"\",1,6\n");
    ImportOptions o;
    o.demoColumn = "skill";
    const ImportResult r = importDataset(file, o);
    ASSERT_EQ(r.dataset.demos.size(), 2u);
    EXPECT_EQ(r.dataset.demos[0].id, "pick, left");
    EXPECT_EQ(r.dataset.demos[1].id, "say \"hi\"");
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].values(1, 0), 6.0);
}

TEST(CsvImport, DemoColumnDropsOnlyTheShortDemo) {
    TempDir dir;
    const auto file = dir.write("all.csv", "id,t,x\nok,0,1\nok,1,2\nshort,0,1\n");
    ImportOptions o;
    o.demoColumn = "id";
    const ImportResult r = importDataset(file, o);
    ASSERT_EQ(r.dataset.demos.size(), 1u);
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems[0].text(),
              file.string() +
                  ":4:7: error: demonstration 'short' has 1 sample(s); at least 2 "
                  "are needed (column 't')");
}

TEST(CsvImport, FullDoublePrecisionOfAbsoluteStamps) {
    TempDir dir;
    const auto file = dir.write("d.csv",
                                "t,x\n1700148724.640,0\n1700148724.650,1\n"
                                "1700148724.660,2\n");
    const ImportResult r = importDataset(file);
    const Demonstration& d = r.dataset.demos[0];
    EXPECT_DOUBLE_EQ(d.startTime, 1700148724.640);
    EXPECT_NEAR(d.duration, 0.02, 1e-6);
    EXPECT_NEAR(d.time[1], 0.5, 1e-5);
}

}  // namespace
}  // namespace sb
