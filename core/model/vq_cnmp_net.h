// The VQ-CNMP network as plain math on a flat parameter vector: the training loss with its exact
// gradient, encoding, decoding and d/dz. Templated on the scalar: float trains, double checks.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <vector>

#include "core/model/net_layout.h"

namespace sb {

template <typename S>
using MatrixX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <typename S>
using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;

// One training batch, preallocated to its capacity; only the leading columns are in use.
// Observation and target points of demo b are the columns [start[b], start[b + 1]).
template <typename S>
struct NetBatch {
    int demos = 0;
    std::vector<int> obsStart;     // demos + 1 offsets into obs
    std::vector<int> targetStart;  // demos + 1 offsets into targetTime / targetValue
    MatrixX<S> obs;                // (1 + D) x capacity, column = [t; standardized values]
    MatrixX<S> targetTime;         // 1 x capacity
    MatrixX<S> targetValue;        // D x capacity, standardized
    std::vector<int> forced;       // code per demo, -1 = nearest
    bool quantize = true;          // false in the warm-up: the decoder sees z_e itself
    // After the warm-up too, the decoder sees z_e; the commitment term keeps it near its code.
    // The trainer sets it only with a forced assignment (TrainConfig::decodeEncoding).
    bool decodeEncoding = false;

    void reserve(int channels, int maxDemos, int obsCapacity, int targetCapacity);
    int obsCount() const { return obsStart[static_cast<size_t>(demos)]; }
    int targetCount() const { return targetStart[static_cast<size_t>(demos)]; }
};

// Loss of one batch: NLL (mean over target points, summed over channels) and the VQ distance
// ||z_e - z_q||^2 / latent (mean over demos). total = nll + (1 + beta) * vq.
struct LossTerms {
    double nll = 0.0;
    double vq = 0.0;
    double total = 0.0;
};

// Intermediate values of one pass, sized for a capacity so training never allocates.
template <typename S>
struct NetWorkspace {
    std::vector<MatrixX<S>> encAct, encDelta;  // per hidden encoder layer: h x points
    MatrixX<S> hMean, dHMean;                  // last hidden, mean per demo: h x demos
    MatrixX<S> ze, zq, dze, dzq;               // latent x demos
    MatrixX<S> dist;                           // codes x demos, squared distances
    std::vector<int> codes;                    // chosen code per demo (-1 = none)
    bool decodeZe = false;                     // the decoder's input is ze (else zq)
    MatrixX<S> zPart, dZPart;                  // first decoder layer, z part: h x demos
    MatrixX<S> timeFeat;                       // decoder time input: (1 + 2F) x targets
    std::vector<MatrixX<S>> decAct, decDelta;  // per hidden decoder layer: h x targets
    MatrixX<S> out, dOut;                      // 2D x targets
    MatrixX<S> sigma, diff;                    // D x targets

    void reserve(const NetLayout& layout, int demos, int points, int targets);
    const MatrixX<S>& decoderInput() const { return decodeZe ? ze : zq; }
};

template <typename S>
class VqCnmpNet {
public:
    using Matrix = MatrixX<S>;
    using Vector = VectorX<S>;

    // sigmaFloor: per-channel lower bound of sigma in standardized units.
    VqCnmpNet(NetLayout layout, double beta, const Eigen::VectorXd& sigmaFloor);

    const NetLayout& layout() const { return layout_; }

    // Makes room for batches up to these sizes (training calls this once).
    void reserve(int demos, int points, int targets) {
        ws_.reserve(layout_, demos, points, targets);
    }

    // Loss of the batch; grad (layout().size entries) is overwritten with its gradient.
    LossTerms lossAndGradient(const S* params, const NetBatch<S>& batch, S* grad);
    // z_e, z_q and chosen codes of the last lossAndGradient call.
    const NetWorkspace<S>& workspace() const { return ws_; }

    // z_e of one observation set, columns [t; standardized values].
    Vector encode(const S* params, const Matrix& obs) const;
    // Standardized mean and sigma (D x T each) at the times, from latent z.
    void decode(const S* params, const Vector& z, const Vector& times, Matrix& mean,
                Matrix& sigma) const;
    // L = sum over times and chosen channels of (scale_c * mean_c(t) + offset_c - target)^2 and
    // dL/dz. targets: channels.size() x T in the units scale/offset map to.
    S meanLossGradient(const S* params, const Vector& z, const Vector& times,
                       const std::vector<int>& channels, const Matrix& targets, const Vector& scale,
                       const Vector& offset, Vector& grad) const;

private:
    void forwardEncoder(const S* params, const Matrix& obs, const std::vector<int>& start,
                        int demos, NetWorkspace<S>& ws) const;
    void quantize(const S* params, const NetBatch<S>& batch, NetWorkspace<S>& ws) const;
    void forwardDecoder(const S* params, const Matrix& times, const std::vector<int>& start,
                        int demos, NetWorkspace<S>& ws) const;
    S nll(const Matrix& values, int targets, NetWorkspace<S>& ws) const;
    // Back from ws.dOut to ws.dzq; weight gradients only when grad is not null.
    void backwardDecoder(const S* params, const std::vector<int>& start, int demos,
                         NetWorkspace<S>& ws, S* grad) const;
    void backwardEncoder(const S* params, const Matrix& obs, const std::vector<int>& start,
                         int demos, NetWorkspace<S>& ws, S* grad) const;

    NetLayout layout_;
    S beta_;
    Vector floor_;
    NetWorkspace<S> ws_;
};

extern template class VqCnmpNet<float>;
extern template class VqCnmpNet<double>;

}  // namespace sb
