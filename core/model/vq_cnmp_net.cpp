// Hand-written forward and backward passes of the VQ-CNMP network, batched over all points.
#include "core/model/vq_cnmp_net.h"

#include <cmath>
#include <numbers>

namespace sb {

namespace {

template <typename S>
Eigen::Map<const MatrixX<S>> weight(const S* p, const DenseLayout& l) {
    return Eigen::Map<const MatrixX<S>>(p + l.weight, l.out, l.in);
}
template <typename S>
Eigen::Map<const VectorX<S>> bias(const S* p, const DenseLayout& l) {
    return Eigen::Map<const VectorX<S>>(p + l.bias, l.out);
}

// out[:, :n] = relu(W in + b)
template <typename S, typename In>
void denseRelu(const S* p, const DenseLayout& l, const In& in, MatrixX<S>& out, int n) {
    auto y = out.leftCols(n);
    y.noalias() = weight(p, l) * in;
    y = (y.colwise() + bias(p, l)).cwiseMax(S(0));
}

// Weight and bias gradient of a dense layer from the delta at its output.
template <typename S, typename D, typename In>
void denseGrad(const DenseLayout& l, const D& delta, const In& in, S* grad) {
    Eigen::Map<MatrixX<S>>(grad + l.weight, l.out, l.in).noalias() = delta * in.transpose();
    Eigen::Map<VectorX<S>>(grad + l.bias, l.out) = delta.rowwise().sum();
}

// prev[:, :n] = W^T delta where the layer's input (a ReLU output) is positive, else 0.
template <typename S, typename D>
void backRelu(const S* p, const DenseLayout& l, const D& delta, const MatrixX<S>& input,
              MatrixX<S>& prev, int n) {
    auto y = prev.leftCols(n);
    y.noalias() = weight(p, l).transpose() * delta;
    y.array() = (input.leftCols(n).array() > S(0)).select(y.array(), S(0));
}

}  // namespace

template <typename S>
void NetBatch<S>::reserve(int channels, int maxDemos, int obsCapacity, int targetCapacity) {
    obsStart.reserve(size_t(maxDemos) + 1);
    targetStart.reserve(size_t(maxDemos) + 1);
    forced.reserve(size_t(maxDemos));
    obs.setZero(1 + channels, obsCapacity);
    targetTime.setZero(1, targetCapacity);
    targetValue.setZero(channels, targetCapacity);
}

template <typename S>
void NetWorkspace<S>::reserve(const NetLayout& layout, int demos, int points, int targets) {
    const size_t encHidden = layout.encoder.size() - 1;
    encAct.resize(encHidden);
    encDelta.resize(encHidden);
    for (size_t l = 0; l < encHidden; ++l) {
        encAct[l].setZero(layout.encoder[l].out, points);
        encDelta[l].setZero(layout.encoder[l].out, points);
    }
    hMean.setZero(layout.encoder.back().in, demos);
    dHMean.setZero(layout.encoder.back().in, demos);
    for (MatrixX<S>* m : {&ze, &zq, &dze, &dzq}) m->setZero(layout.latent, demos);
    dist.setZero(layout.codes, demos);
    codes.assign(size_t(demos), -1);
    zPart.setZero(layout.decoder.front().out, demos);
    dZPart.setZero(layout.decoder.front().out, demos);
    timeFeat.setZero(1 + 2 * layout.timeFeatures, targets);
    const size_t decHidden = layout.decoder.size() - 1;
    decAct.resize(decHidden);
    decDelta.resize(decHidden);
    for (size_t l = 0; l < decHidden; ++l) {
        decAct[l].setZero(layout.decoder[l].out, targets);
        decDelta[l].setZero(layout.decoder[l].out, targets);
    }
    out.setZero(2 * layout.channels, targets);
    dOut.setZero(2 * layout.channels, targets);
    sigma.setZero(layout.channels, targets);
    diff.setZero(layout.channels, targets);
}

template <typename S>
VqCnmpNet<S>::VqCnmpNet(NetLayout layout, double beta, const Eigen::VectorXd& sigmaFloor)
    : layout_(std::move(layout)), beta_(S(beta)), floor_(sigmaFloor.cast<S>()) {}

template <typename S>
void VqCnmpNet<S>::forwardEncoder(const S* params, const Matrix& obs, const std::vector<int>& start,
                                  int demos, NetWorkspace<S>& ws) const {
    const int n = start[size_t(demos)];
    const auto& enc = layout_.encoder;
    const size_t hidden = enc.size() - 1;
    denseRelu(params, enc[0], obs.leftCols(n), ws.encAct[0], n);
    for (size_t l = 1; l < hidden; ++l)
        denseRelu(params, enc[l], ws.encAct[l - 1].leftCols(n), ws.encAct[l], n);
    // The last layer is linear, so averaging before it gives the mean of the z_i exactly and
    // turns a points-wide product into a demos-wide one.
    const Matrix& last = ws.encAct[hidden - 1];
    for (int b = 0; b < demos; ++b) {
        const int s = start[size_t(b)];
        ws.hMean.col(b) = last.middleCols(s, start[size_t(b) + 1] - s).rowwise().mean();
    }
    auto ze = ws.ze.leftCols(demos);
    ze.noalias() = weight(params, enc[hidden]) * ws.hMean.leftCols(demos);
    ze.colwise() += bias(params, enc[hidden]);
}

template <typename S>
void VqCnmpNet<S>::quantize(const S* params, const NetBatch<S>& batch, NetWorkspace<S>& ws) const {
    const Eigen::Map<const Matrix> codebook(params + layout_.codebook, layout_.latent,
                                            layout_.codes);
    ws.decodeZe = batch.quantize && batch.decodeEncoding;
    for (int b = 0; b < batch.demos; ++b) {
        ws.dist.col(b) = (codebook.colwise() - ws.ze.col(b)).colwise().squaredNorm().transpose();
        if (!batch.quantize) {
            ws.zq.col(b) = ws.ze.col(b);
            ws.codes[size_t(b)] = -1;
            continue;
        }
        Eigen::Index k = batch.forced.empty() ? -1 : batch.forced[size_t(b)];
        if (k < 0) ws.dist.col(b).minCoeff(&k);
        ws.codes[size_t(b)] = int(k);
        ws.zq.col(b) = codebook.col(k);
    }
}

template <typename S>
void VqCnmpNet<S>::forwardDecoder(const S* params, const Matrix& times,
                                  const std::vector<int>& start, int demos,
                                  NetWorkspace<S>& ws) const {
    const auto& dec = layout_.decoder;
    const int m = start[size_t(demos)];
    // First layer on [z; time features]: the z part is shared by all targets of a demo.
    const int f = layout_.timeFeatures;
    auto feat = ws.timeFeat.leftCols(m);
    feat.row(0) = times.leftCols(m);
    for (int k = 1; k <= f; ++k) {
        const auto angle = (S(std::numbers::pi * k) * times.leftCols(m).array()).eval();
        feat.row(k) = angle.sin().matrix();
        feat.row(f + k) = angle.cos().matrix();
    }
    const auto w = weight(params, dec[0]);
    auto zPart = ws.zPart.leftCols(demos);
    zPart.noalias() = w.leftCols(layout_.latent) * ws.decoderInput().leftCols(demos);
    zPart.colwise() += bias(params, dec[0]);
    auto first = ws.decAct[0].leftCols(m);
    first.noalias() = w.middleCols(layout_.latent, 1 + 2 * f) * feat;
    for (int b = 0; b < demos; ++b) {
        const int s = start[size_t(b)];
        auto cols = first.middleCols(s, start[size_t(b) + 1] - s);
        cols = (cols.colwise() + zPart.col(b)).cwiseMax(S(0));
    }
    const size_t hidden = dec.size() - 1;
    for (size_t l = 1; l < hidden; ++l)
        denseRelu(params, dec[l], ws.decAct[l - 1].leftCols(m), ws.decAct[l], m);
    auto out = ws.out.leftCols(m);
    out.noalias() = weight(params, dec[hidden]) * ws.decAct[hidden - 1].leftCols(m);
    out.colwise() += bias(params, dec[hidden]);
}

template <typename S>
S VqCnmpNet<S>::nll(const Matrix& values, int m, NetWorkspace<S>& ws) const {
    const int d = layout_.channels;
    const auto raw = ws.out.bottomRows(d).leftCols(m).array();
    auto sigma = ws.sigma.leftCols(m).array();
    sigma = raw.max(S(0)) + (-raw.abs()).exp().log1p();  // softplus without overflow
    ws.sigma.leftCols(m).colwise() += floor_;
    auto diff = ws.diff.leftCols(m).array();
    diff = values.leftCols(m).array() - ws.out.topRows(d).leftCols(m).array();
    const S sum = (sigma.log() + S(0.5) * (diff / sigma).square()).sum();
    const S inv = S(1) / S(m);
    ws.dOut.topRows(d).leftCols(m).array() = -diff / sigma.square() * inv;
    // d/draw = d/dsigma * sigmoid(raw)
    ws.dOut.bottomRows(d).leftCols(m).array() =
        (S(1) / sigma - diff.square() / (sigma.square() * sigma)) * inv / (S(1) + (-raw).exp());
    return sum * inv + S(0.5 * d * std::log(2.0 * std::numbers::pi));
}

template <typename S>
void VqCnmpNet<S>::backwardDecoder(const S* params, const std::vector<int>& start, int demos,
                                   NetWorkspace<S>& ws, S* grad) const {
    const auto& dec = layout_.decoder;
    const int m = start[size_t(demos)];
    for (size_t l = dec.size() - 1; l >= 1; --l) {
        const Matrix& delta = l == dec.size() - 1 ? ws.dOut : ws.decDelta[l];
        if (grad) denseGrad(dec[l], delta.leftCols(m), ws.decAct[l - 1].leftCols(m), grad);
        backRelu(params, dec[l], delta.leftCols(m), ws.decAct[l - 1], ws.decDelta[l - 1], m);
    }
    auto dz = ws.dZPart.leftCols(demos);
    for (int b = 0; b < demos; ++b) {
        const int s = start[size_t(b)];
        dz.col(b) = ws.decDelta[0].middleCols(s, start[size_t(b) + 1] - s).rowwise().sum();
    }
    const int latent = layout_.latent;
    if (grad) {
        Eigen::Map<Matrix> gw(grad + dec[0].weight, dec[0].out, dec[0].in);
        gw.leftCols(latent).noalias() = dz * ws.decoderInput().leftCols(demos).transpose();
        gw.middleCols(latent, 1 + 2 * layout_.timeFeatures).noalias() =
            ws.decDelta[0].leftCols(m) * ws.timeFeat.leftCols(m).transpose();
        Eigen::Map<Vector>(grad + dec[0].bias, dec[0].out) = dz.rowwise().sum();
    }
    ws.dzq.leftCols(demos).noalias() = weight(params, dec[0]).leftCols(latent).transpose() * dz;
}

template <typename S>
void VqCnmpNet<S>::backwardEncoder(const S* params, const Matrix& obs,
                                   const std::vector<int>& start, int demos, NetWorkspace<S>& ws,
                                   S* grad) const {
    const int n = start[size_t(demos)];
    const auto& enc = layout_.encoder;
    const size_t hidden = enc.size() - 1;
    const auto dze = ws.dze.leftCols(demos);
    denseGrad(enc[hidden], dze, ws.hMean.leftCols(demos), grad);
    ws.dHMean.leftCols(demos).noalias() = weight(params, enc[hidden]).transpose() * dze;
    const Matrix& act = ws.encAct[hidden - 1];
    Matrix& delta = ws.encDelta[hidden - 1];
    for (int b = 0; b < demos; ++b) {
        const int s = start[size_t(b)], e = start[size_t(b) + 1];
        const S inv = S(1) / S(e - s);
        for (int j = s; j < e; ++j)
            delta.col(j).array() =
                (act.col(j).array() > S(0)).select(ws.dHMean.col(b).array() * inv, S(0));
    }
    for (size_t l = hidden - 1; l >= 1; --l) {
        denseGrad(enc[l], ws.encDelta[l].leftCols(n), ws.encAct[l - 1].leftCols(n), grad);
        backRelu(params, enc[l], ws.encDelta[l].leftCols(n), ws.encAct[l - 1], ws.encDelta[l - 1],
                 n);
    }
    denseGrad(enc[0], ws.encDelta[0].leftCols(n), obs.leftCols(n), grad);
}

template <typename S>
LossTerms VqCnmpNet<S>::lossAndGradient(const S* params, const NetBatch<S>& batch, S* grad) {
    const int demos = batch.demos;
    forwardEncoder(params, batch.obs, batch.obsStart, demos, ws_);
    quantize(params, batch, ws_);
    forwardDecoder(params, batch.targetTime, batch.targetStart, demos, ws_);
    const S nllValue = nll(batch.targetValue, batch.targetCount(), ws_);
    backwardDecoder(params, batch.targetStart, demos, ws_, grad);

    // ||sg(z_e) - z_q||^2 moves the code, beta ||z_e - sg(z_q)||^2 the encoder. With the nearest
    // code the decoder's gradient at z_q is passed straight through to z_e. With a forced code
    // z_q does not depend on z_e at all, so the exact gradient applies: the decoder's gradient
    // goes to the code itself and the encoder only commits to it. When the decoder sees z_e
    // (decodeEncoding), its gradient goes to z_e, as straight-through passes it.
    Eigen::Map<Matrix> gCodes(grad + layout_.codebook, layout_.latent, layout_.codes);
    gCodes.setZero();
    const S scale = S(2) / S(layout_.latent * demos);
    S vq = 0;
    for (int b = 0; b < demos; ++b) {
        const int k = ws_.codes[size_t(b)];
        if (k < 0) {
            ws_.dze.col(b) = ws_.dzq.col(b);
            continue;
        }
        vq += (ws_.ze.col(b) - ws_.zq.col(b)).squaredNorm();
        const bool forced = !ws_.decodeZe && !batch.forced.empty() && batch.forced[size_t(b)] >= 0;
        if (forced) {
            ws_.dze.col(b) = beta_ * scale * (ws_.ze.col(b) - ws_.zq.col(b));
            gCodes.col(k) += ws_.dzq.col(b) - scale * (ws_.ze.col(b) - ws_.zq.col(b));
        } else {
            ws_.dze.col(b) = ws_.dzq.col(b) + beta_ * scale * (ws_.ze.col(b) - ws_.zq.col(b));
            gCodes.col(k) -= scale * (ws_.ze.col(b) - ws_.zq.col(b));
        }
    }
    vq /= S(layout_.latent * demos);
    backwardEncoder(params, batch.obs, batch.obsStart, demos, ws_, grad);
    const double vqd = double(vq);
    return {double(nllValue), vqd, double(nllValue) + (1.0 + double(beta_)) * vqd};
}

template <typename S>
VectorX<S> VqCnmpNet<S>::encode(const S* params, const Matrix& obs) const {
    const int n = int(obs.cols());
    NetWorkspace<S> ws;
    ws.reserve(layout_, 1, n, 1);
    forwardEncoder(params, obs, {0, n}, 1, ws);
    return ws.ze.col(0);
}

template <typename S>
void VqCnmpNet<S>::decode(const S* params, const Vector& z, const Vector& times, Matrix& mean,
                          Matrix& sigma) const {
    const int t = int(times.size()), d = layout_.channels;
    NetWorkspace<S> ws;
    ws.reserve(layout_, 1, 1, t);
    ws.zq.col(0) = z;
    const Matrix row = times.transpose();
    forwardDecoder(params, row, {0, t}, 1, ws);
    mean = ws.out.topRows(d);
    const auto raw = ws.out.bottomRows(d).array();
    sigma = (raw.max(S(0)) + (-raw.abs()).exp().log1p()).matrix();
    sigma.colwise() += floor_;
}

template <typename S>
S VqCnmpNet<S>::meanLossGradient(const S* params, const Vector& z, const Vector& times,
                                 const std::vector<int>& channels, const Matrix& targets,
                                 const Vector& scale, const Vector& offset, Vector& grad) const {
    const int t = int(times.size());
    NetWorkspace<S> ws;
    ws.reserve(layout_, 1, 1, t);
    ws.zq.col(0) = z;
    const Matrix row = times.transpose();
    const std::vector<int> start{0, t};
    forwardDecoder(params, row, start, 1, ws);
    ws.dOut.setZero();
    S loss = 0;
    for (size_t i = 0; i < channels.size(); ++i) {
        const int c = channels[i];
        for (int j = 0; j < t; ++j) {
            const S r = scale(c) * ws.out(c, j) + offset(c) - targets(Eigen::Index(i), j);
            loss += r * r;
            ws.dOut(c, j) += S(2) * r * scale(c);
        }
    }
    backwardDecoder(params, start, 1, ws, nullptr);
    grad = ws.dzq.col(0);
    return loss;
}

template struct NetBatch<float>;
template struct NetBatch<double>;
template struct NetWorkspace<float>;
template struct NetWorkspace<double>;
template class VqCnmpNet<float>;
template class VqCnmpNet<double>;

}  // namespace sb
