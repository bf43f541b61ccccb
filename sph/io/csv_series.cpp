// SPDX-License-Identifier: BSD-3-Clause
// CSV time series with a fixed header and full-precision numbers.
#include "io/csv_series.hpp"

#include <cmath>

#include "core/error.hpp"

namespace surge {

CsvSeries::CsvSeries(const std::filesystem::path& file, const std::vector<std::string>& columns)
    : n_(columns.size()) {
    std::filesystem::create_directories(file.parent_path());
    f_ = std::fopen(file.string().c_str(), "w");
    if (!f_) throw InputError("cannot write " + file.string());
    std::fputs("time [s]", f_);
    for (const std::string& c : columns) std::fprintf(f_, ",%s", c.c_str());
    std::fputc('\n', f_);
}

CsvSeries::CsvSeries(CsvSeries&& o) noexcept : f_(o.f_), n_(o.n_) { o.f_ = nullptr; }

CsvSeries::~CsvSeries() {
    if (f_) std::fclose(f_);
}

void CsvSeries::row(double time, const std::vector<double>& values) {
    std::fprintf(f_, "%.9g", time);
    for (double v : values) {
        if (std::isfinite(v)) std::fprintf(f_, ",%.9g", v);
        else std::fputs(",nan", f_);
    }
    std::fputc('\n', f_);
}

void CsvSeries::flush() { std::fflush(f_); }

}  // namespace surge
