// One background job at a time on a worker thread, the plumbing every panel task shares: start,
// stop requests, and results delivered on the GUI thread, unless the job was abandoned since
// (a generation counter drops a stale job's late messages).
#pragma once

#include <QMetaObject>
#include <QObject>
#include <stop_token>
#include <thread>
#include <utility>

#include "widgets/shell/tsan_handoff.h"

namespace sb {

class BackgroundWork {
public:
    // Deliveries run in `context`'s thread (the GUI thread) and stop when it is destroyed.
    explicit BackgroundWork(QObject* context) : context_(context) {}
    ~BackgroundWork() { stopAndWait(); }
    BackgroundWork(const BackgroundWork&) = delete;
    BackgroundWork& operator=(const BackgroundWork&) = delete;

    // What a job hands its results to: post(fn) queues fn for the GUI thread; last(fn) does
    // the same and marks the job done there, just before fn runs.
    class Post {
    public:
        template <typename Fn>
        void operator()(Fn fn) const {
            work_->deliver(generation_, std::move(fn), false);
        }
        template <typename Fn>
        void last(Fn fn) const {
            work_->deliver(generation_, std::move(fn), true);
        }

    private:
        friend class BackgroundWork;
        Post(BackgroundWork* work, int generation) : work_(work), generation_(generation) {}
        BackgroundWork* work_;
        int generation_;
    };

    // Runs job(stop_token, Post) on a worker thread; does nothing and returns false while a job
    // runs. The job ends with post.last(...) so that isRunning() turns false.
    template <typename Job>
    bool start(Job job) {
        if (running_) return false;
        running_ = true;
        const Post post(this, ++generation_);
        worker_ = std::jthread(
            [post, job = std::move(job)](std::stop_token stop) mutable { job(stop, post); });
        return true;
    }
    // Returns at once; the job sees the stop token and ends with its last delivery.
    void requestStop() {
        if (running_) worker_.request_stop();
    }
    // Stops and joins; nothing the job had not delivered yet is delivered afterwards.
    void stopAndWait() {
        worker_.request_stop();
        if (worker_.joinable()) worker_.join();
        ++generation_;
        running_ = false;
    }
    bool isRunning() const { return running_; }

private:
    template <typename Fn>
    void deliver(int generation, Fn fn, bool last) {
        QMetaObject::invokeMethod(context_,
                                  HandedOff([this, generation, last, fn = std::move(fn)]() mutable {
                                      if (generation != generation_) return;
                                      if (last) running_ = false;
                                      fn();
                                  }),
                                  Qt::QueuedConnection);
    }

    QObject* context_;
    std::jthread worker_;
    int generation_ = 0;  // GUI thread only
    bool running_ = false;
};

}  // namespace sb
