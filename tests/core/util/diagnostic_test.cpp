// Diagnostic::text(): the compiler-style form editors can jump to.
#include "core/util/diagnostic.h"

#include <gtest/gtest.h>

namespace sb {
namespace {

TEST(Diagnostic, CsvCellErrorNamesFileLineColumnAndColumnHeader) {
    Diagnostic d{Severity::Error, "/path/demo_3.csv", 17, 4, "p_x", "non-numeric cell 'abc'"};
    EXPECT_EQ(d.text(), "/path/demo_3.csv:17:4: error: non-numeric cell 'abc' (column 'p_x')");
}

TEST(Diagnostic, JsonFieldWithoutLineReadsAsField) {
    Diagnostic d{Severity::Error,
                 "d.json",
                 0,
                 0,
                 "demonstrations[3].values[17][2]",
                 "expected a number, got string"};
    EXPECT_EQ(d.text(),
              "d.json: error: expected a number, got string "
              "(field 'demonstrations[3].values[17][2]')");
}

TEST(Diagnostic, WarningAndPartialPositions) {
    Diagnostic w{Severity::Warning, "set", 0, 0, "", "zero-variance channel qz"};
    EXPECT_EQ(w.text(), "set: warning: zero-variance channel qz");
    Diagnostic lineOnly{Severity::Error, "a.csv", 3, 0, "", "no data rows"};
    EXPECT_EQ(lineOnly.text(), "a.csv:3: error: no data rows");
    Diagnostic noFile{Severity::Error, "", 0, 0, "", "oops"};
    EXPECT_EQ(noFile.text(), "error: oops");
}

TEST(Diagnostic, InputErrorCarriesDiagnosticAndText) {
    try {
        failAt("x.csv", 2, 5, "empty cell", "t");
        FAIL() << "failAt returned";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().line, 2);
        EXPECT_EQ(e.diagnostic().column, 5);
        EXPECT_STREQ(e.what(), "x.csv:2:5: error: empty cell (column 't')");
    }
}

}  // namespace
}  // namespace sb
