// Test helper: the message of the InputError an action throws ("" when it throws none).
#pragma once
#include <functional>
#include <string>

#include "input_error.h"

namespace hairshade::test {

inline std::string input_error_of(const std::function<void()>& action) {
    try {
        action();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

} // namespace hairshade::test
