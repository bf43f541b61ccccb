# SPDX-License-Identifier: BSD-3-Clause
"""Making the run copy of a case template: copy, mesh level, end time, decomposition.

The case source is never written to: everything here acts on DIR/case. The template carries
level-1 values in small include files (system/meshLevel, system/endTime) so that it is itself a
valid case; the run copy gets those files rewritten instead of editing the big dictionaries.
"""
import re
import shutil
from pathlib import Path

# Template files that are not part of the OpenFOAM case.
NOT_CASE = ("scene.json", "README.md")


def copy_template(template_dir, case_dir):
    shutil.copytree(template_dir, case_dir,
                    ignore=shutil.ignore_patterns(*NOT_CASE, "__pycache__"))


def initial_fields(case_dir):
    """0.orig -> 0, after meshing: subsetMesh would otherwise rewrite the fields in 0 and give
    the patch it creates `calculated` conditions; setFields then writes into 0."""
    shutil.copytree(Path(case_dir) / "0.orig", Path(case_dir) / "0")


ENTRY = re.compile(r"^(\s*)([A-Za-z]\w*)(\s+)(\d+)(\s*;)", re.M)


def scale_mesh_level(case_dir, level):
    """Multiply every integer entry `name N;` of system/meshLevel by level."""
    path = Path(case_dir) / "system" / "meshLevel"
    text = path.read_text()
    if not ENTRY.search(text):
        raise ValueError("%s has no `name N;` entries to scale" % path)
    text = ENTRY.sub(lambda m: "%s%s%s%d%s" % (m.group(1), m.group(2), m.group(3),
                                               int(m.group(4)) * level, m.group(5)), text)
    path.write_text(text + "// scaled by run --level %d\n" % level)


def set_end_time(case_dir, end_time):
    path = Path(case_dir) / "system" / "endTime"
    path.write_text("// SPDX-License-Identifier: BSD-3-Clause\n"
                    "// Written by run (scene end time or --end-time).\n"
                    "endTime %.10g;\n" % end_time)


def set_subdomains(case_dir, nprocs):
    path = Path(case_dir) / "system" / "decomposeParDict"
    text = path.read_text()
    text, n = re.subn(r"numberOfSubdomains\s+\d+\s*;", "numberOfSubdomains %d;" % nprocs, text)
    text, m = re.subn(r"\bn\s+\(\s*\d+\s+1\s+1\s*\)\s*;", "n           (%d 1 1);" % nprocs, text)
    if n != 1 or m != 1:
        raise ValueError("%s: expected one numberOfSubdomains and one `n (N 1 1)` entry" % path)
    path.write_text(text)
