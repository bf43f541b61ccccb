// SPDX-License-Identifier: BSD-3-Clause
// Reads a results CSV (docs/results-layout.md) into a header and columns.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace surge::test {

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<double>> columns;

    const std::vector<double>& column(const std::string& name) const {
        for (std::size_t k = 0; k < header.size(); ++k)
            if (header[k] == name) return columns[k];
        throw std::runtime_error("no column " + name);
    }
};

inline Table read_csv(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read " + file.string());
    Table t;
    std::string line, cell;
    std::getline(in, line);
    std::stringstream hs(line);
    while (std::getline(hs, cell, ',')) t.header.push_back(cell);
    t.columns.resize(t.header.size());
    while (std::getline(in, line)) {
        std::stringstream ls(line);
        for (std::size_t k = 0; k < t.header.size() && std::getline(ls, cell, ','); ++k)
            t.columns[k].push_back(std::stod(cell));
    }
    return t;
}

}  // namespace surge::test
