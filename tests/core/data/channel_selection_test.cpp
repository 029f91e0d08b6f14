// A dataset narrowed to some of its channels in memory (the Training panel's channel ticks).
#include "core/util/diagnostic.h"
#include "core/data/channel_selection.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/data/importer.h"
#include "core/sim/demonstrator.h"
#include "data_test_util.h"

namespace sb {
namespace {

TEST(ChannelSelection, KeepsColumnsAndStats) {
    test::TempDir dir;
    writeKitchenDataset(dir.path(), 1, 1);  // one demo of each of the ten skills
    const Dataset full = importDataset(dir.path()).dataset;
    const Dataset some = selectChannels(full, {"gripper", "x"});
    EXPECT_EQ(some.channels, (std::vector<std::string>{"gripper", "x"}));
    ASSERT_EQ(some.demos.size(), full.demos.size());
    const Demonstration& a = full.demos[3];
    const Demonstration& b = some.demos[3];
    ASSERT_EQ(b.values.cols(), 2);
    EXPECT_EQ(b.values(5, 0), a.values(5, 7));  // gripper is the kitchen's 8th channel
    EXPECT_EQ(b.values(5, 1), a.values(5, 0));
    // Statistics are per channel, so the selected ones keep theirs.
    EXPECT_EQ(some.stats.mean(0), full.stats.mean(7));
    EXPECT_EQ(some.stats.scale(1), full.stats.scale(0));
    EXPECT_THROW(selectChannels(full, {"nope"}), sb::Error);
}

}  // namespace
}  // namespace sb
