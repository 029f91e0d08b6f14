// NumPy .npy demonstrations: dtypes, versions, time files and every header error.
#include <gtest/gtest.h>

#include <limits>

#include "core/data/importer.h"
#include "data_test_util.h"

namespace sb {
namespace {

using test::errorText;
using test::npyBytes;
using test::npyOf;
using test::TempDir;

// Values v(n, t, d) = 100 n + 10 t + d, for shape (2, 3, 2).
template <typename T>
std::vector<T> sampleValues() {
    std::vector<T> v;
    for (int n = 0; n < 2; ++n)
        for (int t = 0; t < 3; ++t)
            for (int d = 0; d < 2; ++d) v.push_back(static_cast<T>(100 * n + 10 * t + d));
    return v;
}

void expectSampleDataset(const ImportResult& r, const std::string& stem) {
    ASSERT_EQ(r.dataset.demos.size(), 2u);
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"ch0", "ch1"}));
    EXPECT_EQ(r.dataset.demos[0].id, stem + "_000");
    EXPECT_EQ(r.dataset.demos[1].id, stem + "_001");
    EXPECT_EQ(r.dataset.demos[1].samples(), 3);
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].values(2, 1), 121.0);
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(1, 0), 10.0);
}

TEST(NpyImport, Float64AndFloat32WithoutTimeFileUseSampleIndex) {
    TempDir dir;
    const auto f8 = dir.write("f8.npy", npyOf("<f8", "(2, 3, 2)", sampleValues<double>()));
    const auto f4 = dir.write("f4.npy", npyOf("<f4", "(2, 3, 2)", sampleValues<float>(), 2));
    for (const auto& [file, stem] : {std::pair{f8, "f8"}, std::pair{f4, "f4"}}) {
        const ImportResult r = importDataset(file);
        expectSampleDataset(r, stem);
        EXPECT_DOUBLE_EQ(r.dataset.demos[0].startTime, 0.0);
        EXPECT_DOUBLE_EQ(r.dataset.demos[0].duration, 2.0);  // samples 0..2
        EXPECT_DOUBLE_EQ(r.dataset.demos[0].time[1], 0.5);
    }
}

TEST(NpyImport, IntegerDtypesAndVersion3) {
    TempDir dir;
    const auto i4 = dir.write("i4.npy", npyOf("<i4", "(2, 3, 2)", sampleValues<int32_t>()));
    const auto i8 = dir.write("i8.npy", npyOf("<i8", "(2, 3, 2)", sampleValues<int64_t>(), 3));
    const auto u1 = dir.write("u1.npy", npyOf("|u1", "(2, 3, 2)", sampleValues<uint8_t>()));
    expectSampleDataset(importDataset(i4), "i4");
    expectSampleDataset(importDataset(i8), "i8");
    expectSampleDataset(importDataset(u1), "u1");
    const auto i1 =
        dir.write("i1.npy", npyOf("|i1", "(2, 2)", std::vector<int8_t>{-5, 1, 3, -128}));
    const ImportResult r = importDataset(i1);
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(1, 1), -128.0);
}

TEST(NpyImport, SingleDemoTDUsesStemAsId) {
    TempDir dir;
    const auto file =
        dir.write("reach.npy", npyOf("<f8", "(3, 2)", std::vector<double>{0, 1, 2, 3, 4, 5}));
    const ImportResult r = importDataset(file);
    ASSERT_EQ(r.dataset.demos.size(), 1u);
    EXPECT_EQ(r.dataset.demos[0].id, "reach");
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(2, 0), 4.0);
}

TEST(NpyImport, SharedAndPerDemoTimeFiles) {
    TempDir dir;
    const auto data = dir.write("d.npy", npyOf("<f8", "(2, 3, 2)", sampleValues<double>()));
    dir.write("t.npy",
              npyOf("<f8", "(3,)", std::vector<double>{1700000000.5, 1700000001.0, 1700000002.5}));
    dir.write("tn.npy", npyOf("<f4", "(2, 3)", std::vector<float>{0, 1, 2, 5, 6, 9}));
    ImportOptions o;
    o.timeFile = "t.npy";  // relative: found beside the data file
    ImportResult r = importDataset(data, o);
    expectSampleDataset(r, "d");
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].startTime, 1700000000.5);
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].duration, 2.0);
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].time[1], 0.25);
    o.timeFile = dir / "tn.npy";
    r = importDataset(data, o);
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].startTime, 5.0);
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].duration, 4.0);
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].time[1], 0.25);
}

TEST(NpyImport, ChannelSelectionByChName) {
    TempDir dir;
    const auto data = dir.write("d.npy", npyOf("<f8", "(2, 3, 2)", sampleValues<double>()));
    ImportOptions o;
    o.channels = {"ch1"};
    const ImportResult r = importDataset(data, o);
    EXPECT_EQ(r.dataset.channels, (std::vector<std::string>{"ch1"}));
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].values(2, 0), 121.0);
    o.channels = {"ch2"};
    EXPECT_EQ(errorText([&] { importDataset(data, o); }),
              data.string() + ": error: requested channel 'ch2' not found; available: ch0, ch1");
}

class NpyErrors : public ::testing::Test {
protected:
    std::string errorFor(const std::string& bytes, const ImportOptions& options = {}) {
        dir_.write("bad.npy", bytes);
        return errorText([&] { importDataset(file_, options); });
    }
    std::string at(const std::string& rest) const { return file_.string() + rest; }

    TempDir dir_;
    std::filesystem::path file_ = dir_ / "bad.npy";
};

TEST_F(NpyErrors, MagicAndVersion) {
    EXPECT_EQ(errorFor("PK\x03\x04 not numpy"),
              at(": error: not a NumPy .npy file (the magic string \\x93NUMPY is missing)"));
    std::string v9 = npyOf("<f8", "(2, 2)", std::vector<double>{0, 1, 2, 3});
    v9[6] = 9;
    EXPECT_EQ(errorFor(v9),
              at(": error: unsupported .npy format version 9.0 (1.0, 2.0 and 3.0 are read)"));
    EXPECT_EQ(errorFor(std::string("\x93NUMPY\x01", 7)), at(": error: truncated .npy header"));
}

TEST_F(NpyErrors, Dtypes) {
    const std::string data(32, '\0');
    EXPECT_EQ(errorFor(npyBytes(">f8", "(2, 2)", data)),
              at(": error: unsupported big-endian dtype '>f8' (supported: <f4, <f8, <i4, <i8, "
                 "|u1, |i1) (field 'descr')"));
    EXPECT_EQ(errorFor(npyBytes("<c16", "(2, 1)", data)),
              at(": error: unsupported dtype '<c16' (supported: <f4, <f8, <i4, <i8, |u1, |i1) "
                 "(field 'descr')"));
}

TEST_F(NpyErrors, FortranOrder) {
    EXPECT_EQ(errorFor(npyBytes("<f8", "(2, 2)", std::string(32, '\0'), 1, true)),
              at(": error: Fortran-order arrays are not supported; save a C-order array "
                 "(numpy.ascontiguousarray) (field 'fortran_order')"));
}

TEST_F(NpyErrors, Shapes) {
    EXPECT_EQ(errorFor(npyOf("<f8", "(4,)", std::vector<double>{0, 1, 2, 3})),
              at(": error: expected shape (N, T, D) or (T, D) (demos, samples, channels), got "
                 "(4,) (field 'shape')"));
    EXPECT_EQ(errorFor(npyBytes("<f8", "(0, 3, 2)", "")),
              at(": error: shape (0, 3, 2) holds no demonstrations, samples or channels (field "
                 "'shape')"));
    // Found by scripts/fuzz: demos of no samples reached the time matrix (UBSan, null + 8).
    EXPECT_EQ(errorFor(npyBytes("<f8", "(2, 0, 8)", "")),
              at(": error: shape (2, 0, 8) holds no demonstrations, samples or channels (field "
                 "'shape')"));
}

TEST_F(NpyErrors, TruncatedAndExtraData) {
    const std::vector<double> five{0, 1, 2, 3, 4};
    EXPECT_EQ(errorFor(npyOf("<f8", "(1, 3, 2)", five)),
              at(": error: truncated data: shape (1, 3, 2) of <f8 needs 48 bytes, the file has "
                 "40"));
    EXPECT_EQ(errorFor(npyOf("<f8", "(2, 2)", five)),
              at(": error: extra data: shape (2, 2) of <f8 needs 32 bytes, the file has 40"));
    EXPECT_EQ(errorFor(npyOf("<f8", "(4294967296, 4294967296, 4294967296)", five)),
              at(": error: truncated data: shape (4294967296, 4294967296, 4294967296) of <f8 "
                 "needs too many bytes, the file has 40"));
}

TEST_F(NpyErrors, MalformedHeader) {
    std::string bytes = npyOf("<f8", "(2, 2)", std::vector<double>{0, 1, 2, 3});
    const auto brace = bytes.find('{');
    bytes[brace] = '[';
    const std::string text = errorFor(bytes);
    EXPECT_EQ(text.rfind(at(": error: malformed .npy header: expected '{' at offset 0"), 0), 0u)
        << text;
    std::string noShape = npyBytes("<f8", "(2, 2)", std::string(32, '\0'));
    noShape.replace(noShape.find("'shape'"), 7, "'shapE'");
    EXPECT_EQ(errorFor(noShape), at(": error: the .npy header has no 'shape' (field 'shape')"));
    std::string longHeader = npyOf("<f8", "(2, 2)", std::vector<double>{0, 1, 2, 3});
    longHeader[9] = 0x7f;  // announces a header longer than the file
    const std::string t = errorFor(longHeader);
    EXPECT_EQ(t.rfind(at(": error: truncated .npy header: "), 0), 0u) << t;
}

TEST_F(NpyErrors, NonFiniteValuesNameTheIndex) {
    std::vector<double> v = sampleValues<double>();
    v[(1 * 3 + 2) * 2 + 1] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(errorFor(npyOf("<f8", "(2, 3, 2)", v)),
              at(": error: non-finite value (NaN or infinity) at index [1, 2, 1]"));
}

TEST_F(NpyErrors, TimeFileProblems) {
    const auto values = npyOf("<f8", "(2, 3, 2)", sampleValues<double>());
    const auto badShape = dir_.write("t5.npy", npyOf("<f8", "(5,)", std::vector<double>(5, 0)));
    ImportOptions o;
    o.timeFile = badShape;
    EXPECT_EQ(errorFor(values, o),
              badShape.string() +
                  ": error: time shape (5,) does not fit data bad.npy: expected "
                  "(3,) or (2, 3) (field 'shape')");
    const auto repeated =
        dir_.write("tr.npy", npyOf("<f8", "(2, 3)", std::vector<double>{0, 1, 2, 0, 1, 1}));
    o.timeFile = repeated;
    file_ = dir_.write("bad.npy", values);
    const ImportResult r = importDataset(file_, o);
    ASSERT_EQ(r.dataset.demos.size(), 1u);  // the good demo stays
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems[0].text(),
              repeated.string() +
                  ": error: repeated time 1 at sample 2 after 1 at sample 1 in "
                  "demonstration 'bad_001'");
    o.timeFile = dir_ / "missing.npy";
    const std::string t = errorFor(values, o);
    EXPECT_EQ(t, (dir_ / "missing.npy").string() +
                     ": error: cannot open file: No such file or directory");
}

}  // namespace
}  // namespace sb
