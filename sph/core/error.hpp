// SPDX-License-Identifier: BSD-3-Clause
// Error types: a bad scene or command line, and a run that went unstable.
#pragma once

#include <stdexcept>
#include <string>

namespace surge {

// Bad input: the message names the file (and line), the key and what was expected.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The run became unphysical and was stopped; the message gives step, time, particles and likely cause.
struct InstabilityError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace surge
