// Undo and redo stacks of whole snapshots (the editor's Appearance), bounded in length.
#pragma once
#include <cstddef>
#include <deque>
#include <optional>
#include <utility>

namespace hairshade {

template <class State>
class UndoHistory {
public:
    explicit UndoHistory(size_t limit = 200) : limit_(limit) {}

    // `before` was the state until an edit made it something else: it becomes undoable, redo is cleared.
    void record(State before) {
        undo_.push_back(std::move(before));
        if (undo_.size() > limit_) undo_.pop_front();
        redo_.clear();
    }
    // The state to go back to from `current` (which becomes redoable), or nothing.
    std::optional<State> undo(State current) {
        if (undo_.empty()) return std::nullopt;
        State s = std::move(undo_.back());
        undo_.pop_back();
        redo_.push_back(std::move(current));
        return s;
    }
    std::optional<State> redo(State current) {
        if (redo_.empty()) return std::nullopt;
        State s = std::move(redo_.back());
        redo_.pop_back();
        undo_.push_back(std::move(current));
        return s;
    }
    void clear() {
        undo_.clear();
        redo_.clear();
    }
    size_t undo_count() const { return undo_.size(); }
    size_t redo_count() const { return redo_.size(); }

private:
    size_t limit_;
    std::deque<State> undo_, redo_;
};

} // namespace hairshade
