// A Python progress callable as the engine's ProgressFn: called with the GIL held, its exception raised afterwards.
#pragma once
#include <exception>
#include <memory>
#include <mutex>

#include <pybind11/pybind11.h>

#include "progress.h"

namespace hairshade::python {

namespace pybind = pybind11;

// `callback(stage, fraction)` for each step of long work (fraction 0 .. 1 in each stage: "fitting", "optimise",
// "self-shadowing", "reference"), as the command line's progress lines show it. The engine calls it with the
// GIL released, from any thread; the first exception it raises stops further calls and is raised by rethrow().
class PythonProgress {
public:
    explicit PythonProgress(pybind::object callback) : state_(std::make_shared<State>()) {
        state_->callback = std::move(callback);
    }
    ~PythonProgress() {
        pybind::gil_scoped_acquire gil;
        state_->callback = pybind::object();
    }
    PythonProgress(const PythonProgress&) = delete;
    PythonProgress& operator=(const PythonProgress&) = delete;

    ProgressFn fn() const {
        if (state_->callback.is_none()) return {};
        return [state = state_](const std::string& stage, double fraction) {
            std::lock_guard<std::mutex> lock(state->mutex);
            if (state->failure) return;
            pybind::gil_scoped_acquire gil;
            try {
                state->callback(stage, fraction);
            } catch (...) {
                state->failure = std::current_exception();
            }
        };
    }
    // With the GIL held: raises what the callback raised, if it did.
    void rethrow() const {
        if (state_->failure) std::rethrow_exception(state_->failure);
    }

private:
    struct State {
        pybind::object callback = pybind::none();
        std::mutex mutex;
        std::exception_ptr failure;
    };
    std::shared_ptr<State> state_;
};

} // namespace hairshade::python
