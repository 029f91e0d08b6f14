// Bad CSV input gives an error naming file, line, column and header.
#include <gtest/gtest.h>

#include "core/data/importer.h"
#include "data_test_util.h"

namespace sb {
namespace {

using test::errorText;
using test::TempDir;

class CsvErrors : public ::testing::Test {
protected:
    // Imports one CSV file with `text` and returns the error text.
    std::string errorFor(const std::string& text, const ImportOptions& options = {}) {
        dir_.write("demo_3.csv", text);
        return errorText([&] { importDataset(file_, options); });
    }
    std::string at(const std::string& rest) const { return file_.string() + rest; }

    TempDir dir_;
    std::filesystem::path file_ = dir_ / "demo_3.csv";
};

TEST_F(CsvErrors, NonNumericCell) {
    EXPECT_EQ(errorFor("t,a,p_x\n0,1,2\n1,2,abc\n"),
              at(":3:5: error: non-numeric cell 'abc' (column 'p_x')"));
}

TEST_F(CsvErrors, NanAndInfText) {
    EXPECT_EQ(errorFor("t,x\n0,1\n1,nan\n"),
              at(":3:3: error: non-finite value 'nan' (NaN and infinity are not allowed) "
                 "(column 'x')"));
    EXPECT_EQ(errorFor("t,x\n0,-inf\n1,2\n"),
              at(":2:3: error: non-finite value '-inf' (NaN and infinity are not allowed) "
                 "(column 'x')"));
    EXPECT_EQ(errorFor("t,x\n0,1\nNaN,2\n"),
              at(":3:1: error: non-finite value 'NaN' (NaN and infinity are not allowed) "
                 "(column 't')"));
}

TEST_F(CsvErrors, NumberOutOfRange) {
    EXPECT_EQ(errorFor("t,x\n0,1e999\n1,2\n"),
              at(":2:3: error: number out of range '1e999' (column 'x')"));
}

TEST_F(CsvErrors, EmptyCell) {
    EXPECT_EQ(errorFor("t,x,y\n0,1,2\n1,,2\n"), at(":3:3: error: empty cell (column 'x')"));
}

TEST_F(CsvErrors, RaggedRows) {
    EXPECT_EQ(errorFor("t,x,y\n0,1,2\n1,2\n"),
              at(":3:4: error: row has 2 cells, the header has 3 (too few) (column 'y')"));
    EXPECT_EQ(errorFor("t,x,y\n0,1,2\n1,2,3,4\n"),
              at(":3:7: error: row has 4 cells, the header has 3 (too many)"));
}

TEST_F(CsvErrors, TimeGoingBackwardsNamesBothLines) {
    EXPECT_EQ(errorFor("t,x\n0,1\n2,1\n1.5,1\n"),
              at(":4:1: error: time goes backwards: 1.5 at line 4 after 2 at line 3 in "
                 "demonstration 'demo_3' (column 't')"));
}

TEST_F(CsvErrors, RepeatedTimeNamesBothLines) {
    EXPECT_EQ(errorFor("t,x\n0,1\n\n0,2\n"),
              at(":4:1: error: repeated time 0 at line 4 after 0 at line 2 in demonstration "
                 "'demo_3' (column 't')"));
}

TEST_F(CsvErrors, FewerThanTwoRows) {
    EXPECT_EQ(errorFor("t,x\n0,1\n"),
              at(":2:1: error: demonstration 'demo_3' has 1 sample(s); at least 2 are needed "
                 "(column 't')"));
    EXPECT_EQ(errorFor("t,x\n"), at(":1: error: no data rows after the header"));
    EXPECT_EQ(errorFor(""), at(": error: empty file: no header row"));
}

TEST_F(CsvErrors, RequestedChannelMissingListsColumns) {
    ImportOptions o;
    o.channels = {"x", "q_w"};
    EXPECT_EQ(errorFor("t,x,y\n0,1,2\n1,2,3\n", o),
              at(": error: requested channel 'q_w' not found; available: t, x, y"));
}

TEST_F(CsvErrors, RequestedStringColumnIsNonNumeric) {
    ImportOptions o;
    o.channels = {"x", "frame_id"};
    EXPECT_EQ(errorFor("t,x,frame_id\n0,1,base\n1,2,base\n", o),
              at(":2:5: error: non-numeric cell 'base' (column 'frame_id')"));
}

TEST_F(CsvErrors, HeaderProblems) {
    EXPECT_EQ(errorFor("t,x,x\n0,1,2\n1,2,3\n"),
              at(":1:5: error: duplicate column name 'x' in header (also column 2)"));
    EXPECT_EQ(errorFor("t,,y\n0,1,2\n1,2,3\n"), at(":1:3: error: empty column name in header"));
    EXPECT_EQ(errorFor("t,name\n0,a\n1,b\n"),
              at(":1: error: no numeric channel column besides the time; columns: t, name"));
}

TEST_F(CsvErrors, DemoAndTimeColumnOptions) {
    ImportOptions o;
    o.demoColumn = "episode";
    EXPECT_EQ(errorFor("t,x\n0,1\n1,2\n", o),
              at(":1: error: demo column 'episode' not in header; columns: t, x"));
    o.demoColumn = "id";
    EXPECT_EQ(errorFor("id,t,x\na,0,1\n,1,2\n", o), at(":3:1: error: empty demo id (column 'id')"));
    ImportOptions time;
    time.timeColumn = "secs";
    EXPECT_EQ(errorFor("t,x\n0,1\n1,2\n", time),
              at(":1: error: time column 'secs' not in header; columns: t, x"));
}

TEST_F(CsvErrors, UnsupportedExtension) {
    const auto file = dir_.write("demo.xlsx", "t,x\n0,1\n1,2\n");
    EXPECT_EQ(errorText([&] { importDataset(file); }),
              file.string() +
                  ": error: unsupported file type '.xlsx' (expected .csv, .tsv, .txt, .json, "
                  ".npy, .hdf5 or .h5)");
}

}  // namespace
}  // namespace sb
