// SPDX-License-Identifier: BSD-3-Clause
// Reads surge's particle output back with VTK's own XML reader, as ParaView would.
#pragma once

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace surge::test {

// The .vtp files a .pvd series lists, in order.
inline std::vector<std::filesystem::path> pvd_files(const std::filesystem::path& pvd) {
    std::ifstream in(pvd);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::filesystem::path> files;
    const std::regex ds("file=\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), ds); it != std::sregex_iterator(); ++it)
        files.push_back(pvd.parent_path() / (*it)[1].str());
    return files;
}

inline vtkSmartPointer<vtkPolyData> read_vtp(const std::filesystem::path& file) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.string().c_str());
    reader->Update();
    vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
    return out;
}

}  // namespace surge::test
