// SPDX-License-Identifier: BSD-3-Clause
// run.json writer (a flat object; strings escaped).
#include "io/run_record.hpp"

#include <fstream>
#include <sstream>

namespace surge {

namespace {

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out + "\"";
}

}  // namespace

void write_run_record(const std::filesystem::path& file, const RunRecord& r) {
    std::ostringstream dx;
    dx << r.resolution_m * 1000 << " mm";
    std::ofstream f(file);
    f.precision(10);
    f << "{\n"
      << "  \"method\": \"sph\",\n"
      << "  \"scene\": " << quoted(r.scene) << ",\n"
      << "  \"engine\": \"surge\",\n"
      << "  \"engine_version\": " << quoted(r.engine_version) << ",\n"
      << "  \"resolution_m\": " << r.resolution_m << ",\n"
      << "  \"resolution_label\": " << quoted("dx = " + dx.str()) << ",\n"
      << "  \"particles\": " << r.particles << ",\n"
      << "  \"particles_lost\": " << r.particles_lost << ",\n"
      << "  \"steps\": " << r.steps << ",\n"
      << "  \"end_time_s\": " << r.end_time_s << ",\n"
      << "  \"wall_s\": " << r.wall_s << ",\n"
      << "  \"particle_steps_per_s\": " << r.particle_steps_per_s << ",\n"
      << "  \"threads\": " << r.threads << ",\n"
      << "  \"peak_memory_kb\": " << r.peak_memory_kb << ",\n"
      << "  \"status\": " << quoted(r.status) << ",\n"
      << "  \"measurements\": [";
    for (std::size_t k = 0; k < r.measurements.size(); ++k) f << (k ? ", " : "") << quoted(r.measurements[k]);
    f << "]\n}\n";
}

}  // namespace surge
