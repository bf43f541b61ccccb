// SPDX-License-Identifier: BSD-3-Clause
// A time series written as CSV: header `time [s],<quantity> [<unit>],...`, one row per sample,
// `nan` where a quantity is undefined (docs/results-layout.md).
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace surge {

class CsvSeries {
public:
    // columns: "x_front [m]", ... (the time column is added first).
    CsvSeries(const std::filesystem::path& file, const std::vector<std::string>& columns);
    ~CsvSeries();
    CsvSeries(const CsvSeries&) = delete;
    CsvSeries& operator=(const CsvSeries&) = delete;
    CsvSeries(CsvSeries&& o) noexcept;

    void row(double time, const std::vector<double>& values);
    void flush();

private:
    std::FILE* f_ = nullptr;
    std::size_t n_ = 0;
};

}  // namespace surge
