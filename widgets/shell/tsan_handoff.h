// Qt's event queue orders everything a worker thread did before a queued call runs on the GUI
// thread, but Debian's Qt is not built with ThreadSanitizer, so the ThreadSanitizer build
// (scripts/test) cannot see that order and would report each queued call as a race on its own
// captures. HandedOff(fn) wraps a function about to be queued so that it can: moving it into
// Qt's queue releases, calling it acquires first and releases last (Qt may destroy it on either
// thread), destroying it acquires. In other builds it only calls fn.
#pragma once

#include <utility>

#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define SB_TSAN 1
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
#endif
#endif

namespace sb {

class TsanHandOff {
public:
    TsanHandOff() = default;
#ifdef SB_TSAN
    TsanHandOff(const TsanHandOff&) = delete;
    TsanHandOff(TsanHandOff&&) noexcept { __tsan_release(&token_); }
    ~TsanHandOff() { __tsan_acquire(&token_); }
    void acquire() const { __tsan_acquire(&token_); }
    void release() const { __tsan_release(&token_); }

private:
    // One token for every hand-off: coarser than Qt's real order, never finer.
    inline static char token_ = 0;
#else
    void acquire() const {}
    void release() const {}
#endif
};

template <typename Fn>
class HandedOff {
public:
    explicit HandedOff(Fn fn) : fn_(std::move(fn)) {}
    void operator()() {
        handOff_.acquire();
        fn_();
        handOff_.release();
    }

private:
    Fn fn_;
    TsanHandOff handOff_;  // after fn_: moved after it, destroyed before it
};

}  // namespace sb
