// One CPU task on its own thread (an SRBF refit, a shadow recomputation) with progress, its result or its error.
#pragma once
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace hairshade {

// Progress a task reports: a stage name and its fraction done.
class JobProgress {
public:
    void report(const std::string& stage, double fraction) {
        std::lock_guard<std::mutex> lock(mutex_);
        stage_ = stage;
        fraction_ = fraction;
    }
    std::string stage() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return stage_;
    }
    double fraction() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return fraction_;
    }

private:
    mutable std::mutex mutex_;
    std::string stage_ = "starting";
    double fraction_ = 0.0;
};

// The task must touch no GL (it runs off the GL thread) and nothing the caller changes meanwhile: it gets
// its inputs by value. The thread is detached when the job is dropped unfinished (the shared state keeps
// what it uses alive), so that closing the editor never waits for a long fit.
template <class Result>
class BackgroundJob {
public:
    BackgroundJob(std::string what, std::function<Result(JobProgress&)> task) : state_(std::make_shared<State>()) {
        state_->what = std::move(what);
        std::shared_ptr<State> state = state_;
        thread_ = std::thread([state, task = std::move(task)] {
            try {
                Result r = task(state->progress);
                std::lock_guard<std::mutex> lock(state->mutex);
                state->result = std::move(r);
            } catch (const std::exception& e) {
                std::lock_guard<std::mutex> lock(state->mutex);
                state->error = e.what();
            } catch (...) {
                std::lock_guard<std::mutex> lock(state->mutex);
                state->error = "unknown failure";
            }
            state->done = true;
        });
    }
    ~BackgroundJob() {
        if (thread_.joinable()) {
            if (state_->done)
                thread_.join();
            else
                thread_.detach();
        }
    }
    BackgroundJob(const BackgroundJob&) = delete;
    BackgroundJob& operator=(const BackgroundJob&) = delete;

    const std::string& what() const { return state_->what; }
    bool done() const { return state_->done; }
    const JobProgress& progress() const { return state_->progress; }
    // After done(): the result, or nothing and error() says why.
    std::optional<Result> take_result() {
        join();
        std::lock_guard<std::mutex> lock(state_->mutex);
        return std::move(state_->result);
    }
    std::string error() {
        join();
        std::lock_guard<std::mutex> lock(state_->mutex);
        return state_->error;
    }

private:
    struct State {
        std::string what;
        JobProgress progress;
        std::atomic<bool> done{false};
        std::mutex mutex;
        std::optional<Result> result;
        std::string error;
    };
    void join() {
        if (thread_.joinable()) thread_.join();
    }
    std::shared_ptr<State> state_;
    std::thread thread_;
};

} // namespace hairshade
