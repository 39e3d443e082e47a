// The exception for bad user input (a file, a parameter, a query): the executables map it to exit code 2.
#pragma once
#include <stdexcept>
#include <string>

namespace hairshade {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

} // namespace hairshade
