// Model files: exact round trip, and clear errors for damaged files.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>

#include "core/model/checkpoint.h"
#include "core/model/trainer.h"
#include "core/util/resources.h"
#include "shapes.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

class Checkpoint : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ =
            fs::temp_directory_path() / ("sb_checkpoint_" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    static const VqCnmp& model() {
        static const VqCnmp m = [] {
            TrainConfig c;
            c.iterations = 150;
            c.warmup = 50;
            return train(test::threeShapes(2, 20), test::smallModel(3), c, 9).model;
        }();
        return m;
    }
    std::string bytes() const { return serializeModel(model()); }
    fs::path write(const std::string& data, const char* name) const {
        const fs::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << data;
        return p;
    }
    static std::string loadError(const fs::path& p) {
        try {
            loadModel(p);
        } catch (const CheckpointError& e) {
            return e.what();
        }
        return "no error";
    }

    fs::path dir_;
};

bool same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return a.size() == b.size() &&
           std::memcmp(a.data(), b.data(), size_t(a.size()) * sizeof(double)) == 0;
}

TEST_F(Checkpoint, SaveLoadReproducesOutputsBitExactly) {
    const fs::path file = dir_ / "m.sbmodel";
    saveModel(model(), file);
    const VqCnmp loaded = loadModel(file);
    EXPECT_EQ(loaded.parameters(), model().parameters());
    EXPECT_EQ(loaded.channels(), model().channels());
    EXPECT_EQ(loaded.record().seed, 9u);
    EXPECT_EQ(loaded.record().iterations, 150);
    EXPECT_EQ(loaded.record().finalLoss.total, model().record().finalLoss.total);
    const Eigen::VectorXd t = VqCnmp::evenTimes(17);
    for (int k = 0; k < 3; ++k) {
        const Decoding a = model().decode(k, t), b = loaded.decode(k, t);
        EXPECT_TRUE(same(a.mean, b.mean));
        EXPECT_TRUE(same(a.sigma, b.sigma));
    }
    const Demonstration demo = test::threeShapes(1, 25, 77).demos[2];
    const Encoding a = model().encode(demo), b = loaded.encode(demo);
    EXPECT_EQ(a.code, b.code);
    EXPECT_TRUE(same(a.distances, b.distances));
    EXPECT_FALSE(fs::exists(dir_ / "m.sbmodel.bak"));
}

// The file says how its model was trained, every setting and the software's version, so a
// model can be told apart from one trained otherwise without its report.
TEST_F(Checkpoint, AModelKeepsEveryTrainingSetting) {
    const VqCnmp loaded = deserializeModel(bytes(), "m");
    ASSERT_FALSE(loaded.record().config.empty());
    EXPECT_EQ(loaded.record().config, model().record().config);
    const nlohmann::json stored = nlohmann::json::parse(loaded.record().config);
    EXPECT_EQ(stored["software"], softwareVersion());
    ModelConfig m;
    TrainConfig t;
    readTrainingConfig(stored, "m", "config", m, t);
    EXPECT_EQ(t.iterations, 150);
    EXPECT_EQ(t.warmup, 50);
    EXPECT_EQ(m.codes, 3);
    TrainConfig expected;
    expected.iterations = 150;
    expected.warmup = 50;
    EXPECT_FALSE(
        trainingConfigDifference(stored, trainingConfigJson(test::smallModel(3), expected), ""));
    expected.fitRestarts = 7;
    const auto d =
        trainingConfigDifference(stored, trainingConfigJson(test::smallModel(3), expected), "");
    ASSERT_TRUE(d);
    EXPECT_EQ(d->path, "train.fitRestarts");
    EXPECT_EQ(d->now, "7");
}

// A damaged file can claim any layer size; a claim no CPU could train is refused by name before
// any size arithmetic could overflow.
TEST_F(Checkpoint, AbsurdLayerSizesAreRefusedByName) {
    ModelConfig c = test::smallModel(3);
    c.encoderHidden = {1 << 20};
    EXPECT_EQ(validateModelConfig(c), "encoderHidden sizes must be in 1..65536");
    c = test::smallModel(3);
    c.latent = 1 << 30;
    EXPECT_EQ(validateModelConfig(c), "latent must be at most 65536 (got 1073741824)");
    c = test::smallModel(3);
    c.decoderHidden.assign(65, 8);
    EXPECT_NE(validateModelConfig(c).find("at most 64 layers"), std::string::npos);
    EXPECT_EQ(validateModelConfig(test::smallModel(3)), "");
}

TEST_F(Checkpoint, FlippedByteIsReportedAsCorrupt) {
    std::string data = bytes();
    data[data.size() / 2] = char(data[data.size() / 2] ^ 0x10);
    const std::string e = loadError(write(data, "flipped.sbmodel"));
    EXPECT_NE(e.find("flipped.sbmodel"), std::string::npos) << e;
    EXPECT_NE(e.find("checksum"), std::string::npos) << e;
}

TEST_F(Checkpoint, TruncatedFileIsReported) {
    const std::string data = bytes();
    for (size_t keep : {size_t(0), size_t(5), size_t(15), size_t(30), data.size() - 1}) {
        const std::string e = loadError(write(data.substr(0, keep), "cut.sbmodel"));
        EXPECT_TRUE(e.find("truncated") != std::string::npos ||
                    e.find("not a skillbench model") != std::string::npos)
            << keep << ": " << e;
    }
}

TEST_F(Checkpoint, WrongVersionAndForeignFilesAreReported) {
    std::string data = bytes();
    data[8] = 7;  // version field follows the 8-byte magic
    const std::string e = loadError(write(data, "v7.sbmodel"));
    EXPECT_NE(e.find("version 7"), std::string::npos) << e;
    EXPECT_NE(loadError(write("t,x\n0,1\n", "a.csv")).find("not a skillbench model"),
              std::string::npos);
    EXPECT_NE(loadError(dir_ / "missing.sbmodel").find("cannot open"), std::string::npos);
}

TEST_F(Checkpoint, TimeFeaturesRoundTripAndVersionOneFilesStillLoad) {
    ModelConfig config = model().config();
    config.timeFeatures = 5;
    const VqCnmp withFeatures(
        config, model().channels(), model().standardization(), model().sigmaFloor(),
        std::vector<float>(size_t(makeNetLayout(config, model().channelCount()).size), 0.01f));
    EXPECT_EQ(deserializeModel(serializeModel(withFeatures), "f").config().timeFeatures, 5);

    // A version 1 file is this one without the timeFeatures field (after latent, both layer
    // lists, codes and three doubles), without the pose map (an empty text after the
    // channels, the standardization and the sigma floor) and without the training settings (a
    // text after the training record), under a version 1 header.
    const std::string now = bytes();
    const ModelConfig& c = model().config();
    const size_t at = 4 + 4 + 4 * c.encoderHidden.size() + 4 + 4 * c.decoderHidden.size() + 4 + 24;
    std::string payload = now.substr(24);
    size_t poseMapAt = at + 4 + 4 + 3 * 8 * model().channels().size();
    for (const std::string& name : model().channels()) poseMapAt += 4 + name.size();
    ASSERT_EQ(payload.substr(poseMapAt, 4), std::string(4, '\0'));  // an empty pose map
    const size_t configAt = poseMapAt + 4 + 8 + 4 + 8 + 4 + 8 + 1 + 3 * 8;
    std::uint32_t configSize = 0;
    std::memcpy(&configSize, payload.data() + configAt, 4);
    EXPECT_NE(payload.substr(configAt + 4, configSize).find("\"learningRate\""), std::string::npos);
    payload.erase(configAt, 4 + configSize);
    payload.erase(poseMapAt, 4);
    payload.erase(at, 4);
    auto put = [](std::string& out, size_t pos, std::uint64_t v, int n) {
        for (int i = 0; i < n; ++i) out[pos + size_t(i)] = char((v >> (8 * i)) & 0xff);
    };
    std::string old = now.substr(0, 24) + payload;
    put(old, 8, 1, 4);
    put(old, 12, payload.size(), 8);
    put(old, 20, crc32(payload), 4);
    const VqCnmp loaded = loadModel(write(old, "v1.sbmodel"));
    EXPECT_EQ(loaded.config().timeFeatures, 0);
    EXPECT_EQ(loaded.parameters(), model().parameters());
}

TEST_F(Checkpoint, ThePoseMapRoundTrips) {
    VqCnmp withMap = model();
    PoseMap map;
    map.position = {"pos_x", "pos_y", "pos_z"};
    map.positionUnit = LengthUnit::Millimetre;
    map.gripper = "g";
    map.gripperOpen = 96;
    map.gripperClosed = 55;
    map.time = "stamp";
    withMap.setPoseMap(map);
    const VqCnmp back = deserializeModel(serializeModel(withMap), "m");
    EXPECT_EQ(describePoseMap(back.poseMap()), describePoseMap(map));
    EXPECT_FALSE(deserializeModel(bytes(), "m").poseMap().known());
}

TEST_F(Checkpoint, Crc32MatchesTheStandardCheckValue) {
    EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
}

}  // namespace
}  // namespace sb
