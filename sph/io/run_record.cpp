// SPDX-License-Identifier: BSD-3-Clause
// run.json writer (a flat object; strings escaped) and the reader of the few fields --resume needs.
#include "io/run_record.hpp"

#include <unistd.h>

#include <fstream>
#include <iterator>
#include <regex>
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
    const std::filesystem::path tmp = file.string() + ".tmp";
    {
        std::ofstream f(tmp);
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
          << "  \"device\": " << quoted(r.device) << ",\n"
          << "  \"precision\": " << quoted(r.precision) << ",\n"
          << "  \"peak_memory_kb\": " << r.peak_memory_kb << ",\n";
        if (r.neighbour_list_builds) f << "  \"neighbour_list_builds\": " << *r.neighbour_list_builds << ",\n";
        f << "  \"status\": " << quoted(r.status) << ",\n";
        if (!r.stop_reason.empty()) f << "  \"stop_reason\": " << quoted(r.stop_reason) << ",\n";
        f << "  \"segments\": " << r.segments << ",\n";
        if (r.checkpoint_time_s) f << "  \"checkpoint_time_s\": " << *r.checkpoint_time_s << ",\n";
        f << "  \"pid\": " << r.pid << ",\n"
          << "  \"host\": " << quoted(r.host) << ",\n"
          << "  \"measurements\": [";
        for (std::size_t k = 0; k < r.measurements.size(); ++k) f << (k ? ", " : "") << quoted(r.measurements[k]);
        f << "]\n}\n";
        if (!f.flush()) throw std::runtime_error("cannot write " + tmp.string());
    }
    std::filesystem::rename(tmp, file);
}

std::string this_host() {
    char name[256] = {};
    gethostname(name, sizeof name - 1);
    return name;
}

std::optional<RunStatus> read_run_status(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) return std::nullopt;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    RunStatus s;
    std::smatch m;
    if (!std::regex_search(text, m, std::regex(R"re("status": "([^"]*)")re"))) return std::nullopt;
    s.status = m[1];
    if (std::regex_search(text, m, std::regex(R"re("pid": ([0-9]+))re"))) s.pid = std::stol(m[1]);
    if (std::regex_search(text, m, std::regex(R"re("host": "([^"]*)")re"))) s.host = m[1];
    return s;
}

}  // namespace surge
