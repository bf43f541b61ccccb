# SPDX-License-Identifier: BSD-3-Clause
# bench/pair_cost.cpp: the cost of a rate pass and of its parts, per particle and per pair (bench/README.md).
add_executable(surge_pair_cost pair_cost.cpp)
target_link_libraries(surge_pair_cost PRIVATE surge_sph)
# bench/thread_scaling.cpp: the speed-up between two thread counts within one run (bench/README.md).
add_executable(surge_thread_scaling thread_scaling.cpp)
target_link_libraries(surge_thread_scaling PRIVATE surge_sph CLI11::CLI11)
