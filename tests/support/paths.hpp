// SPDX-License-Identifier: BSD-3-Clause
// Where tests find the project's files and write their runs.
#pragma once

#include <filesystem>
#include <string>

namespace surge::test {

inline std::filesystem::path source(const std::string& rel) { return std::filesystem::path(SURGE_SOURCE_DIR) / rel; }

// A fresh, empty folder for one test's results.
inline std::filesystem::path fresh_output(const std::string& name) {
    const auto p = std::filesystem::path(SURGE_TEST_OUTPUT) / name;
    std::filesystem::remove_all(p);
    return p;
}

}  // namespace surge::test
