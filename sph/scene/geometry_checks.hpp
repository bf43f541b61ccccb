// SPDX-License-Identifier: BSD-3-Clause
// Refuses scene geometry that makes no sense, with the reason.
#pragma once

#include "scene/table_reader.hpp"

namespace surge {

void check_geometry(const TableReader& top, const Scene& s);

}  // namespace surge
