# SPDX-License-Identifier: BSD-3-Clause
# bench/pair_cost.cpp: the cost of a rate pass and of its parts, per particle and per pair (bench/README.md).
add_executable(surge_pair_cost pair_cost.cpp)
target_link_libraries(surge_pair_cost PRIVATE surge_sph)
