// Finite-difference checks (double) of the hand-written VQ-CNMP gradients.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "core/model/vq_cnmp_net.h"
#include "core/util/rng.h"

namespace sb {
namespace {

using Net = VqCnmpNet<double>;
using Batch = NetBatch<double>;
constexpr double kTolerance = 1e-5;

ModelConfig smallConfig() {
    ModelConfig c;
    c.latent = 16;
    c.encoderHidden = {12, 10};
    c.decoderHidden = {11, 9};
    c.codes = 4;
    return c;
}

struct Fixture {
    explicit Fixture(int timeFeatures = 0) : Fixture(withTimeFeatures(timeFeatures)) {}
    explicit Fixture(const ModelConfig& config) : layout(makeNetLayout(config, 3)) { setUp(); }
    static ModelConfig withTimeFeatures(int f) {
        ModelConfig c = smallConfig();
        c.timeFeatures = f;
        return c;
    }

    NetLayout layout;
    Net net{layout, 0.25, Eigen::Vector3d(1e-3, 0.05, 0.2)};
    std::vector<double> params;
    Batch batch;

    void setUp() {
        const std::vector<float> init = initialParameters(layout, 7);
        params.assign(init.begin(), init.end());
        Rng rng(11);
        // Bigger codes than the init so the VQ terms are not negligible.
        for (Eigen::Index i = layout.codebook; i < layout.size; ++i)
            params[size_t(i)] = rng.uniform(-0.5, 0.5);
        const std::vector<int> obs{3, 1, 5}, targets{2, 4, 1};
        batch.reserve(3, 3, 9, 7);
        batch.demos = 3;
        batch.obsStart = {0, 3, 4, 9};
        batch.targetStart = {0, 2, 6, 7};
        batch.obs.setRandom();
        batch.obs.row(0) = batch.obs.row(0).cwiseAbs();
        batch.targetTime.setRandom();
        batch.targetTime = batch.targetTime.cwiseAbs();
        batch.targetValue.setRandom();
        batch.forced = {-1, -1, -1};
        net.reserve(3, 9, 7);
    }

    std::vector<double> gradient() {
        std::vector<double> g(size_t(layout.size));
        net.lossAndGradient(params.data(), batch, g.data());
        return g;
    }
    LossTerms loss() {
        std::vector<double> g(size_t(layout.size));
        return net.lossAndGradient(params.data(), batch, g.data());
    }
};

// Central differences of f over parameters [from, from + count).
std::vector<double> numeric(std::vector<double>& params, Eigen::Index from, Eigen::Index count,
                            const std::function<double()>& f) {
    const double h = 1e-6;
    std::vector<double> out;
    for (Eigen::Index i = from; i < from + count; ++i) {
        double& p = params[size_t(i)];
        const double keep = p;
        p = keep + h;
        const double up = f();
        p = keep - h;
        const double down = f();
        p = keep;
        out.push_back((up - down) / (2 * h));
    }
    return out;
}

double relativeError(const std::vector<double>& analytic, Eigen::Index from,
                     const std::vector<double>& num) {
    double diff = 0, norm = 0;
    for (size_t i = 0; i < num.size(); ++i) {
        const double a = analytic[size_t(from) + i];
        diff += (a - num[i]) * (a - num[i]);
        norm += a * a + num[i] * num[i];
    }
    EXPECT_GT(norm, 1e-20) << "gradient block is all zero, the check would be vacuous";
    return std::sqrt(diff / norm);
}

void checkLayers(Fixture& fx, const std::vector<DenseLayout>& layers, const char* what) {
    const std::vector<double> g = fx.gradient();
    for (size_t l = 0; l < layers.size(); ++l) {
        const DenseLayout& layer = layers[l];
        const Eigen::Index count = Eigen::Index(layer.in + 1) * layer.out;
        const auto num = numeric(fx.params, layer.weight, count, [&] { return fx.loss().total; });
        EXPECT_LT(relativeError(g, layer.weight, num), kTolerance) << what << " layer " << l;
    }
}

TEST(NetGradient, EveryLayerWithoutQuantization) {
    Fixture fx;
    fx.batch.quantize = false;  // the warm-up loss: the NLL alone, differentiable everywhere
    checkLayers(fx, fx.layout.encoder, "encoder");
    checkLayers(fx, fx.layout.decoder, "decoder");
}

TEST(NetGradient, WholeLossWrtDecoderWithQuantization) {
    Fixture fx;
    EXPECT_GT(fx.loss().vq, 0.0);
    checkLayers(fx, fx.layout.decoder, "decoder");
}

TEST(NetGradient, NllMatchesGaussianWithSoftplusSigma) {
    Fixture fx;
    fx.batch.quantize = false;
    const LossTerms terms = fx.loss();
    const auto& ws = fx.net.workspace();
    double sum = 0;
    for (int b = 0; b < 3; ++b) {
        Eigen::VectorXd times(fx.batch.targetStart[size_t(b) + 1] -
                              fx.batch.targetStart[size_t(b)]);
        for (Eigen::Index j = 0; j < times.size(); ++j)
            times(j) = fx.batch.targetTime(0, fx.batch.targetStart[size_t(b)] + j);
        Eigen::MatrixXd mean, sigma;
        fx.net.decode(fx.params.data(), ws.ze.col(b), times, mean, sigma);
        for (Eigen::Index j = 0; j < times.size(); ++j) {
            for (int c = 0; c < 3; ++c) {
                const double y = fx.batch.targetValue(c, fx.batch.targetStart[size_t(b)] + j);
                const double s = sigma(c, j), r = y - mean(c, j);
                sum += 0.5 * std::log(2 * M_PI) + std::log(s) + 0.5 * r * r / (s * s);
            }
        }
    }
    EXPECT_NEAR(terms.nll, sum / 7.0, 1e-12);
    EXPECT_EQ(terms.vq, 0.0);
}

TEST(NetGradient, DecoderInputGradientIsWhatStraightThroughPasses) {
    Fixture fx;
    fx.gradient();
    const auto& ws = fx.net.workspace();
    const Eigen::MatrixXd dzq = ws.dzq.leftCols(3);
    const std::vector<int> codes(ws.codes.begin(), ws.codes.begin() + 3);
    // The straight-through relation itself.
    const double scale = 2.0 / (16 * 3);
    const Eigen::MatrixXd want = dzq + 0.25 * scale * (ws.ze.leftCols(3) - ws.zq.leftCols(3));
    EXPECT_LT((ws.dze.leftCols(3) - want).norm(), 1e-14);
    // dzq is the decoder's gradient at its input: d(nll)/d(code) sums it over the users.
    const int k = codes[0];
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(16);
    for (int b = 0; b < 3; ++b)
        if (codes[size_t(b)] == k) expected += dzq.col(b);
    const Eigen::Index at = fx.layout.codebook + k * fx.layout.latent;
    const auto num = numeric(fx.params, at, fx.layout.latent, [&] { return fx.loss().nll; });
    const std::vector<double> ana(expected.data(), expected.data() + expected.size());
    EXPECT_LT(relativeError(ana, 0, num), kTolerance);
}

TEST(NetGradient, CodebookTermMovesOnlyTheChosenCodes) {
    Fixture fx;
    const std::vector<double> g = fx.gradient();
    const std::vector<int> codes(fx.net.workspace().codes.begin(),
                                 fx.net.workspace().codes.begin() + 3);
    const Eigen::Index n = Eigen::Index(fx.layout.latent) * fx.layout.codes;
    // z_e does not depend on the codebook, so d(vq)/d(codebook) is the codebook term's gradient.
    const auto num = numeric(fx.params, fx.layout.codebook, n, [&] { return fx.loss().vq; });
    EXPECT_LT(relativeError(g, fx.layout.codebook, num), kTolerance);
    int unused = 0;
    for (int k = 0; k < fx.layout.codes; ++k) {
        if (std::find(codes.begin(), codes.end(), k) != codes.end()) continue;
        ++unused;
        for (Eigen::Index i = 0; i < fx.layout.latent; ++i)
            EXPECT_EQ(g[size_t(fx.layout.codebook + k * fx.layout.latent + i)], 0.0);
    }
    EXPECT_GT(unused, 0);
}

TEST(NetGradient, ForcedCodesGetTheExactGradient) {
    Fixture fx;
    fx.batch.forced = {2, 0, 2};  // code 2 is shared by two demos
    const std::vector<double> g = fx.gradient();
    // With the code fixed, z_q = code: the code gets d(nll + ||sg(z_e) - code||^2) ...
    const Eigen::Index n = Eigen::Index(fx.layout.latent) * fx.layout.codes;
    const auto num = numeric(fx.params, fx.layout.codebook, n, [&] {
        const LossTerms l = fx.loss();
        return l.nll + l.vq;
    });
    EXPECT_LT(relativeError(g, fx.layout.codebook, num), kTolerance);
    // ... and the encoder only beta * d||z_e - sg(code)||^2.
    for (const DenseLayout& layer : fx.layout.encoder) {
        const Eigen::Index count = Eigen::Index(layer.in + 1) * layer.out;
        const auto enc =
            numeric(fx.params, layer.weight, count, [&] { return 0.25 * fx.loss().vq; });
        EXPECT_LT(relativeError(g, layer.weight, enc), kTolerance);
    }
}

TEST(NetGradient, EncoderGetsStraightThroughPlusCommitment) {
    Fixture fx;
    const std::vector<double> g = fx.gradient();
    const auto& ws = fx.net.workspace();
    const Eigen::MatrixXd dzq = ws.dzq.leftCols(3), zq = ws.zq.leftCols(3);
    // Surrogate whose true gradient is the straight-through one:
    // sum_b <dzq_b, z_e_b> + beta * ||z_e_b - sg(z_q_b)||^2 / (latent * B).
    auto surrogate = [&] {
        double f = 0;
        for (int b = 0; b < 3; ++b) {
            const int s = fx.batch.obsStart[size_t(b)], e = fx.batch.obsStart[size_t(b) + 1];
            const Eigen::MatrixXd obs = fx.batch.obs.middleCols(s, e - s);
            const Eigen::VectorXd ze = fx.net.encode(fx.params.data(), obs);
            f += dzq.col(b).dot(ze) + 0.25 * (ze - zq.col(b)).squaredNorm() / (16 * 3);
        }
        return f;
    };
    for (const DenseLayout& layer : fx.layout.encoder) {
        const Eigen::Index count = Eigen::Index(layer.in + 1) * layer.out;
        const auto num = numeric(fx.params, layer.weight, count, surrogate);
        EXPECT_LT(relativeError(g, layer.weight, num), kTolerance);
    }
}

TEST(NetGradient, MeanLossGradientWrtZ) {
    Fixture fx;
    Eigen::VectorXd z = Eigen::VectorXd::Random(16);
    const Eigen::VectorXd times = (Eigen::VectorXd(3) << 0.1, 0.5, 0.9).finished();
    const std::vector<int> channels{0, 2};
    const Eigen::MatrixXd targets = Eigen::MatrixXd::Random(2, 3);
    const Eigen::Vector3d scale(2.0, 0.5, 3.0), offset(1.0, -1.0, 0.5);
    Eigen::VectorXd grad;
    const double loss =
        fx.net.meanLossGradient(fx.params.data(), z, times, channels, targets, scale, offset, grad);
    EXPECT_GT(loss, 0.0);
    std::vector<double> zv(z.data(), z.data() + z.size());
    auto f = [&] {
        const Eigen::VectorXd zz = Eigen::Map<Eigen::VectorXd>(zv.data(), 16);
        Eigen::VectorXd unused;
        return fx.net.meanLossGradient(fx.params.data(), zz, times, channels, targets, scale,
                                       offset, unused);
    };
    const auto num = numeric(zv, 0, 16, f);
    const std::vector<double> ana(grad.data(), grad.data() + grad.size());
    EXPECT_LT(relativeError(ana, 0, num), kTolerance);
}

TEST(NetGradient, TimeFeaturesAndDecodedEncodings) {
    // The planning model: sin/cos time features, and with forced codes the decoder sees z_e.
    Fixture fx(3);
    EXPECT_EQ(fx.layout.decoder[0].in, 16 + 1 + 6);
    fx.batch.quantize = false;
    checkLayers(fx, fx.layout.decoder, "decoder with time features");
    fx.batch.quantize = true;
    fx.batch.forced = {2, 0, 2};
    fx.batch.decodeEncoding = true;
    const std::vector<double> g = fx.gradient();
    EXPECT_GT(fx.loss().vq, 0.0);
    // The code no longer feeds the decoder: it only follows its encodings ...
    const Eigen::Index n = Eigen::Index(fx.layout.latent) * fx.layout.codes;
    const auto codes = numeric(fx.params, fx.layout.codebook, n, [&] { return fx.loss().vq; });
    EXPECT_LT(relativeError(g, fx.layout.codebook, codes), kTolerance);
    // ... while the encoder gets the decoder's gradient and commits to its code.
    for (const DenseLayout& layer : fx.layout.encoder) {
        const Eigen::Index count = Eigen::Index(layer.in + 1) * layer.out;
        const auto enc = numeric(fx.params, layer.weight, count, [&] {
            const LossTerms l = fx.loss();
            return l.nll + 0.25 * l.vq;
        });
        EXPECT_LT(relativeError(g, layer.weight, enc), kTolerance);
    }
    for (const DenseLayout& layer : fx.layout.decoder) {
        const Eigen::Index count = Eigen::Index(layer.in + 1) * layer.out;
        const auto dec = numeric(fx.params, layer.weight, count, [&] { return fx.loss().nll; });
        EXPECT_LT(relativeError(g, layer.weight, dec), kTolerance);
    }
}

}  // namespace
}  // namespace sb
