// summarizeDataset: one greppable line per demo.
#include "core/data/summary.h"

#include <gtest/gtest.h>

namespace sb {
namespace {

TEST(Summary, OneLinePerDemoWithRanges) {
    Dataset set;
    set.channels = {"x", "gripper"};
    Demonstration d;
    d.id = "demo_000";
    d.duration = 12.3456;
    d.time = Eigen::VectorXd::LinSpaced(3, 0, 1);
    d.values.resize(3, 2);
    d.values << 0.123456, 1, -2.5, 0, 1e-7, 1;
    set.demos = {d, d};
    set.demos[1].id = "demo_001";
    set.demos[1].duration = 0.5;
    EXPECT_EQ(summarizeDemonstration(set, set.demos[0]),
              "demo_000  samples=3  duration=12.346s  x[-2.5,0.1235] gripper[0,1]");
    EXPECT_EQ(summarizeDataset(set),
              "demo_000  samples=3  duration=12.346s  x[-2.5,0.1235] gripper[0,1]\n"
              "demo_001  samples=3  duration=0.500s  x[-2.5,0.1235] gripper[0,1]\n");
}

}  // namespace
}  // namespace sb
