// Writing and reading model files field by field, with bounds checks on every read.
#include "core/model/checkpoint.h"

#include <array>
#include <bit>
#include <fstream>
#include <sstream>

#include "core/util/atomic_file.h"

namespace sb {

namespace {

constexpr std::string_view kMagic = "SBVQCNMP";
constexpr size_t kHeaderSize = 8 + 4 + 8 + 4;  // magic, version, payload size, crc

constexpr std::array<std::uint32_t, 256> crcTable() {
    std::array<std::uint32_t, 256> table{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        table[i] = c;
    }
    return table;
}

class Writer {
public:
    void u8(std::uint8_t v) { out_.push_back(char(v)); }
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) u8(std::uint8_t(v >> (8 * i)));
    }
    void u64(std::uint64_t v) {
        for (int i = 0; i < 8; ++i) u8(std::uint8_t(v >> (8 * i)));
    }
    void i32(int v) { u32(std::uint32_t(v)); }
    void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
    void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
    void text(const std::string& s) {
        u32(std::uint32_t(s.size()));
        out_ += s;
    }
    void ints(const std::vector<int>& v) {
        i32(int(v.size()));
        for (int x : v) i32(x);
    }
    void vec(const Eigen::VectorXd& v) {
        for (Eigen::Index i = 0; i < v.size(); ++i) f64(v(i));
    }
    std::string& bytes() { return out_; }

private:
    std::string out_;
};

class Reader {
public:
    Reader(std::string_view bytes, std::string name) : in_(bytes), name_(std::move(name)) {}

    std::uint8_t u8(const char* field) {
        need(1, field);
        return std::uint8_t(in_[pos_++]);
    }
    std::uint32_t u32(const char* field) {
        need(4, field);
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v |= std::uint32_t(std::uint8_t(in_[pos_++])) << (8 * i);
        return v;
    }
    std::uint64_t u64(const char* field) {
        need(8, field);
        std::uint64_t v = 0;
        for (int i = 0; i < 8; ++i) v |= std::uint64_t(std::uint8_t(in_[pos_++])) << (8 * i);
        return v;
    }
    int i32(const char* field) { return int(u32(field)); }
    float f32(const char* field) { return std::bit_cast<float>(u32(field)); }
    double f64(const char* field) { return std::bit_cast<double>(u64(field)); }
    // A count that must fit in what is left, at `unit` bytes per item.
    size_t count(const char* field, size_t unit, size_t max = 1u << 30) {
        const std::uint32_t n = u32(field);
        if (n > max || n * unit > in_.size() - pos_) fail(std::string("implausible ") + field);
        return n;
    }
    std::string text(const char* field) {
        const size_t n = count(field, 1);
        std::string s(in_.substr(pos_, n));
        pos_ += n;
        return s;
    }
    std::vector<int> ints(const char* field) {
        std::vector<int> v(count(field, 4, 1 << 16));
        for (int& x : v) x = i32(field);
        return v;
    }
    Eigen::VectorXd vec(Eigen::Index n, const char* field) {
        Eigen::VectorXd v(n);
        for (Eigen::Index i = 0; i < n; ++i) v(i) = f64(field);
        return v;
    }
    bool atEnd() const { return pos_ == in_.size(); }
    [[noreturn]] void fail(const std::string& what) const {
        throw CheckpointError(name_ + ": " + what + " (corrupt model file)");
    }

private:
    void need(size_t n, const char* field) const {
        if (in_.size() - pos_ < n)
            throw CheckpointError(name_ + ": truncated while reading " + field);
    }
    std::string_view in_;
    std::string name_;
    size_t pos_ = 0;
};

void writePayload(const VqCnmp& model, Writer& w) {
    const ModelConfig& c = model.config();
    w.i32(c.latent);
    w.ints(c.encoderHidden);
    w.ints(c.decoderHidden);
    w.i32(c.codes);
    w.f64(c.beta);
    w.f64(c.sigmaMin);
    w.f64(c.sigmaFloorRel);
    w.i32(c.timeFeatures);
    w.u32(std::uint32_t(model.channels().size()));
    for (const std::string& name : model.channels()) w.text(name);
    w.vec(model.standardization().mean);
    w.vec(model.standardization().scale);
    w.vec(model.sigmaFloor());
    w.text(model.poseMap().known() ? poseMapJson(model.poseMap()).dump() : std::string());
    const TrainingRecord& r = model.record();
    w.u64(r.seed);
    w.i32(r.iterations);
    w.f64(r.seconds);
    w.i32(r.batch);
    w.f64(r.learningRate);
    w.u8(r.forced ? 1 : 0);
    w.f64(r.finalLoss.nll);
    w.f64(r.finalLoss.vq);
    w.f64(r.finalLoss.total);
    w.text(r.config);
    w.u64(model.parameters().size());
    for (float p : model.parameters()) w.f32(p);
}

TrainingRecord readRecord(Reader& r, std::uint32_t version) {
    TrainingRecord rec;
    rec.seed = r.u64("seed");
    rec.iterations = r.i32("iterations");
    rec.seconds = r.f64("seconds");
    rec.batch = r.i32("batch");
    rec.learningRate = r.f64("learning rate");
    rec.forced = r.u8("forced") != 0;
    rec.finalLoss.nll = r.f64("final nll");
    rec.finalLoss.vq = r.f64("final vq");
    rec.finalLoss.total = r.f64("final loss");
    if (version >= 4) {
        rec.config = r.text("training config");
        if (!rec.config.empty()) {
            try {
                ModelConfig model;
                TrainConfig train;
                readTrainingConfig(nlohmann::json::parse(rec.config), "model file",
                                   "training config", model, train);
            } catch (const std::exception& e) {
                r.fail(std::string("training config: ") + e.what());
            }
        }
    }
    return rec;
}

VqCnmp readPayload(Reader& r, std::uint32_t version) {
    ModelConfig c;
    c.latent = r.i32("latent");
    c.encoderHidden = r.ints("encoder layers");
    c.decoderHidden = r.ints("decoder layers");
    c.codes = r.i32("codes");
    c.beta = r.f64("beta");
    c.sigmaMin = r.f64("sigmaMin");
    c.sigmaFloorRel = r.f64("sigmaFloorRel");
    if (version >= 2) c.timeFeatures = r.i32("timeFeatures");
    if (const std::string e = validateModelConfig(c); !e.empty()) r.fail("model settings: " + e);
    std::vector<std::string> channels(r.count("channel count", 4, 1 << 16));
    for (std::string& name : channels) name = r.text("channel name");
    const Eigen::Index d = Eigen::Index(channels.size());
    Standardization stats;
    stats.mean = r.vec(d, "standardization mean");
    stats.scale = r.vec(d, "standardization scale");
    const Eigen::VectorXd floor = r.vec(d, "sigma floor");
    PoseMap poseMap;
    if (version >= 3) {
        const std::string text = r.text("pose map");
        if (!text.empty()) {
            try {
                poseMap = parsePoseMap(nlohmann::json::parse(text), "pose map");
            } catch (const std::exception& e) {
                r.fail(std::string("pose map: ") + e.what());
            }
        }
    }
    const TrainingRecord rec = readRecord(r, version);
    const std::uint64_t n = r.u64("parameter count");
    if (n != std::uint64_t(makeNetLayout(c, int(d)).size)) r.fail("parameter count mismatch");
    std::vector<float> params(n);
    for (float& p : params) p = r.f32("parameters");
    if (!r.atEnd()) r.fail("unexpected bytes after the parameters");
    try {
        VqCnmp model(c, std::move(channels), std::move(stats), floor, std::move(params), rec);
        model.setPoseMap(std::move(poseMap));
        return model;
    } catch (const std::exception& e) {
        r.fail(e.what());
    }
}

}  // namespace

std::uint32_t crc32(std::string_view bytes) {
    static constexpr std::array<std::uint32_t, 256> table = crcTable();
    std::uint32_t c = 0xFFFFFFFFu;
    for (char ch : bytes) c = table[(c ^ std::uint8_t(ch)) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

std::string serializeModel(const VqCnmp& model) {
    Writer payload;
    writePayload(model, payload);
    Writer out;
    out.bytes() = std::string(kMagic);
    out.u32(kCheckpointVersion);
    out.u64(payload.bytes().size());
    out.u32(crc32(payload.bytes()));
    out.bytes() += payload.bytes();
    return std::move(out.bytes());
}

VqCnmp deserializeModel(std::string_view bytes, const std::string& name) {
    if (bytes.size() < kMagic.size() || bytes.substr(0, kMagic.size()) != kMagic)
        throw CheckpointError(name + ": not a skillbench model file (no SBVQCNMP header)");
    Reader header(bytes.substr(kMagic.size()), name);
    const std::uint32_t version = header.u32("version");
    if (version < 1 || version > kCheckpointVersion)
        throw CheckpointError(name + ": model file version " + std::to_string(version) +
                              ", this build reads versions 1 to " +
                              std::to_string(kCheckpointVersion));
    const std::uint64_t size = header.u64("payload size");
    const std::uint32_t crc = header.u32("checksum");
    const std::string_view payload = bytes.substr(std::min(bytes.size(), kHeaderSize));
    if (payload.size() < size)
        throw CheckpointError(name + ": truncated: " + std::to_string(payload.size()) + " of " +
                              std::to_string(size) + " payload bytes");
    if (payload.size() > size)
        throw CheckpointError(name + ": " + std::to_string(payload.size() - size) +
                              " unexpected bytes after the model (corrupt model file)");
    if (crc32(payload) != crc)
        throw CheckpointError(name + ": checksum mismatch (corrupt model file)");
    Reader r(payload, name);
    return readPayload(r, version);
}

void saveModel(const VqCnmp& model, const std::filesystem::path& file) {
    AtomicWriteOptions options;
    options.keepBackup = false;
    writeFileAtomically(file, serializeModel(model), options);
}

VqCnmp loadModel(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw CheckpointError(file.string() + ": cannot open model file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return deserializeModel(buffer.str(), file.string());
}

}  // namespace sb
