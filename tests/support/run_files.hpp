// SPDX-License-Identifier: BSD-3-Clause
// What tests read back from a run's folder, and a scene run as a test parameter.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace surge::test {

inline std::string read_file(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every measurements/*.csv of a run, by file name.
inline std::map<std::string, std::string> measurements(const std::filesystem::path& out) {
    std::map<std::string, std::string> m;
    for (const auto& e : std::filesystem::directory_iterator(out / "measurements")) m[e.path().filename()] = read_file(e.path());
    return m;
}

// A scene file (relative to the source tree) with --set overrides, named for the test's name.
struct SceneCase {
    const char* name;
    const char* scene;
    std::vector<std::string> overrides;
};

inline void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.name; }

}  // namespace surge::test
