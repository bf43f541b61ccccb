// SPDX-License-Identifier: BSD-3-Clause
// Writes snapshots as VTK XML PolyData (.vtp, one per output time) and a ParaView .pvd series index.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "io/snapshot.hpp"

namespace surge {

class VtkSeries {
public:
    VtkSeries(std::filesystem::path folder, std::string basename);

    // Writes one .vtp and rewrites the .pvd, so a run stopped at any point leaves a valid series.
    void write(const Snapshot& s);

    const std::filesystem::path& folder() const { return folder_; }
    std::filesystem::path pvd_path() const { return folder_ / (basename_ + ".pvd"); }

private:
    std::filesystem::path folder_;
    std::string basename_;
    std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace surge
