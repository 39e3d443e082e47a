// A thread of its own for a GL context: jobs run on it one at a time while the caller waits, so that a
// Renderer can be used from any Python thread (a context is current on one thread only).
#pragma once
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace hairshade::python {

class GlThread {
public:
    GlThread() : thread_([this] { loop(); }) {}
    ~GlThread() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
        }
        wake_.notify_all();
        thread_.join();
    }
    GlThread(const GlThread&) = delete;
    GlThread& operator=(const GlThread&) = delete;

    // Runs `job` on the thread and waits for it; rethrows what it threw. Callers from several threads take turns.
    void run(const std::function<void()>& job) {
        std::lock_guard<std::mutex> turn(turn_);
        std::unique_lock<std::mutex> lock(mutex_);
        job_ = &job, failure_ = nullptr, done_ = false;
        wake_.notify_all();
        finished_.wait(lock, [this] { return done_; });
        if (failure_) std::rethrow_exception(failure_);
    }

private:
    void loop() {
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            wake_.wait(lock, [this] { return stop_ || job_; });
            if (stop_) return;
            const std::function<void()>* job = job_;
            lock.unlock();
            std::exception_ptr failure;
            try {
                (*job)();
            } catch (...) {
                failure = std::current_exception();
            }
            lock.lock();
            job_ = nullptr, failure_ = failure, done_ = true;
            finished_.notify_all();
        }
    }

    std::mutex turn_;  // one caller at a time
    std::mutex mutex_; // the fields below
    std::condition_variable wake_, finished_;
    const std::function<void()>* job_ = nullptr;
    std::exception_ptr failure_;
    bool done_ = false, stop_ = false;
    std::thread thread_; // last: started once the fields above exist
};

} // namespace hairshade::python
