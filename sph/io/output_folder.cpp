// SPDX-License-Identifier: BSD-3-Clause
// Output folder preparation.
#include "io/output_folder.hpp"

#include "core/error.hpp"

namespace surge {

void prepare_output_folder(const std::filesystem::path& folder, bool overwrite) {
    namespace fs = std::filesystem;
    if (fs::exists(folder)) {
        if (!fs::is_directory(folder)) throw InputError("--output " + folder.string() + ": exists and is not a folder");
        if (!fs::is_empty(folder)) {
            if (!overwrite)
                throw InputError("--output " + folder.string() +
                                 ": the folder is not empty; pass --overwrite to replace an earlier run's results, "
                                 "or choose another folder");
            for (const char* entry : {"run.json", "log.txt", "measurements", "particles"})
                fs::remove_all(folder / entry);
        }
    }
    fs::create_directories(folder);
}

}  // namespace surge
