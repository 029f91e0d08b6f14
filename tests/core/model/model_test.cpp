// Inference API of a trained VQ-CNMP: units, free latents, d/dz in original units.
#include <gtest/gtest.h>

#include "core/util/diagnostic.h"
#include "core/model/trainer.h"
#include "shapes.h"

namespace sb {
namespace {

const VqCnmp& trained() {
    static const VqCnmp m = [] {
        Dataset data = test::threeShapes(2, 20);
        for (Demonstration& d : data.demos)
            d.values.col(1) = (d.values.col(1).array() * 100.0 + 50.0).matrix();
        TrainConfig c;
        c.iterations = 100;
        c.warmup = 50;
        return train(data, test::smallModel(3), c, 2).model;
    }();
    return m;
}

TEST(Model, DecodeIsInOriginalUnits) {
    const Decoding d = trained().decode(0, VqCnmp::evenTimes(5));
    ASSERT_EQ(d.mean.rows(), 5);
    ASSERT_EQ(d.mean.cols(), 2);
    const Standardization& s = trained().standardization();
    EXPECT_GT(s.scale(1), 10.0);  // channel y was scaled by 100
    // The model works on standardized values: the first decoder output times the scale.
    EXPECT_GT(d.sigma(0, 1), trained().sigmaFloor()(1) * s.scale(1) * 0.999);
    EXPECT_TRUE((d.sigma.array() > 0).all());
}

TEST(Model, CodeDecodeEqualsFreeLatentDecode) {
    const Eigen::VectorXd t = VqCnmp::evenTimes(7);
    const Decoding a = trained().decode(1, t);
    const Decoding b = trained().decode(trained().code(1), t);
    EXPECT_EQ(a.mean, b.mean);
    EXPECT_THROW(trained().decode(3, t), std::out_of_range);
    EXPECT_THROW(trained().decode(Eigen::VectorXd::Zero(4), t), sb::Error);
}

TEST(Model, EncodeGivesDistanceToEveryCode) {
    const Demonstration demo = test::threeShapes(1, 20).demos[0];
    const Encoding e = trained().encode(demo.time, demo.values);
    ASSERT_EQ(e.distances.size(), 3);
    EXPECT_EQ(e.distances.minCoeff(), e.distances(e.code));
    EXPECT_NEAR(e.distances(e.code), (trained().code(e.code) - e.latent).norm(), 1e-12);
    EXPECT_THROW(trained().encode(demo.time, Eigen::MatrixXd::Zero(20, 3)), sb::Error);
}

TEST(Model, MeanLossGradientInOriginalUnits) {
    const VqCnmp& m = trained();
    const Eigen::VectorXd z = m.code(2);
    const Eigen::VectorXd t = (Eigen::VectorXd(2) << 0.3, 0.8).finished();
    const Eigen::MatrixXd target = (Eigen::MatrixXd(2, 1) << 40.0, 60.0).finished();
    Eigen::VectorXd grad;
    const double loss = m.meanLossGradient(z, t, {1}, target, grad);
    const Decoding d = m.decode(z, t);
    const double expected = std::pow(d.mean(0, 1) - 40.0, 2) + std::pow(d.mean(1, 1) - 60.0, 2);
    EXPECT_NEAR(loss, expected, 1e-9 * std::max(1.0, expected));
    // Finite differences along the gradient direction.
    const double h = 1e-5;
    const Eigen::VectorXd dir = grad.normalized();
    Eigen::VectorXd unused;
    const double up = m.meanLossGradient(z + h * dir, t, {1}, target, unused);
    const double down = m.meanLossGradient(z - h * dir, t, {1}, target, unused);
    EXPECT_NEAR((up - down) / (2 * h), grad.norm(), 1e-5 * grad.norm());
}

}  // namespace
}  // namespace sb
