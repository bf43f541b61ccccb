# SPDX-License-Identifier: BSD-3-Clause
"""Which time folders a killed run wrote whole, read from its interFoam logs (no OpenFOAM)."""
import mesh_info
import run_case


def step(t, finished=True, courant=True):
    text = ("Courant Number mean: 0.01 max: 0.2\n" if courant else "") + "Time = %s\n\n" % t
    text += "DICPCG:  Solving for p_rgh, Initial residual = 1e-3, No Iterations 3\n"
    return text + ("ExecutionTime = 1.5 s  ClockTime = 2 s\n\n" if finished else "")


def write_log(case, name, body, procs=1):
    header = "Create mesh for time = 0\n\n" + ("nProcs : %d\n" % procs if procs > 1 else "")
    (case / name).write_text(header + body)


def test_a_step_cut_off_before_its_execution_time_is_not_a_whole_write(tmp_path):
    write_log(tmp_path, "log.interFoam", step("0.05") + step("0.1", finished=False))
    assert mesh_info.finished_writes(tmp_path) == {"0.05"}


def test_in_parallel_a_step_counts_once_a_later_line_needs_every_rank(tmp_path):
    write_log(tmp_path, "log.interFoam", step("0.05") + step("0.1"), procs=2)
    assert mesh_info.finished_writes(tmp_path) == {"0.05"}
    write_log(tmp_path, "log.interFoam", step("0.05") + step("0.1") + "End\n", procs=2)
    assert mesh_info.finished_writes(tmp_path) == {"0.05", "0.1"}


def test_every_segment_log_counts_in_segment_order(tmp_path):
    write_log(tmp_path, "log.interFoam", step("0.05"))
    write_log(tmp_path, "log.interFoam.2", step("0.1"))
    write_log(tmp_path, "log.interFoam.10", step("0.15", finished=False))
    assert [p.name for p in mesh_info.interfoam_logs(tmp_path)] == [
        "log.interFoam", "log.interFoam.2", "log.interFoam.10"]
    assert mesh_info.finished_writes(tmp_path) == {"0.05", "0.1"}


def test_the_part_written_folders_are_moved_aside_not_deleted(tmp_path):
    for t in ["0", "0.05", "0.1"]:
        (tmp_path / t).mkdir()
        (tmp_path / t / "U").write_text("field at %s" % t)
    (tmp_path / "processor0" / "0.1").mkdir(parents=True)
    (tmp_path / "cut_off_writes" / "0.1").mkdir(parents=True)   # from an earlier cut
    write_log(tmp_path, "log.interFoam", step("0.05") + step("0.1", finished=False))
    start = run_case.latest_whole_time(tmp_path, ["0", "0.05", "0.1"])
    assert start == "0.05"
    said = []
    run_case.set_aside_later_writes(tmp_path, start, log=said.append)
    assert sorted(p.name for p in tmp_path.iterdir() if p.name[0].isdigit()) == ["0", "0.05"]
    assert (tmp_path / "cut_off_writes" / "0.1.2" / "U").read_text() == "field at 0.1"
    assert (tmp_path / "cut_off_writes" / "processor0" / "0.1").is_dir()
    assert not (tmp_path / "processor0" / "0.1").exists()
    assert len(said) == 2 and "cut off while written" in said[0]


def test_with_no_log_only_the_initial_folder_is_whole(tmp_path):
    assert run_case.latest_whole_time(tmp_path, ["0", "0.05"]) == "0"
