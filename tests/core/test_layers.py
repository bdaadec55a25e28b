"""The layering check of the C core (scripts/check_core_layers.py): the project's core/ has no
include or call cycle, and the check finds one, by a call or by an include, where there is."""
import subprocess
import sys

import pytest

from scenes import REPO

CHECK = REPO / "scripts" / "check_core_layers.py"


def check(*args):
    return subprocess.run([sys.executable, str(CHECK), *map(str, args)], capture_output=True, text=True,
                          timeout=300, stdin=subprocess.DEVNULL)


def test_core_has_no_cycle():
    r = check()
    assert r.returncode == 0, r.stdout + r.stderr
    assert "no include or call cycle" in r.stdout


def write(d, name, c, h=None):
    (d / f"{name}.c").write_text(c)
    if h is not None:
        (d / f"{name}.h").write_text(h)


@pytest.mark.parametrize("cycle_by", ["call", "include"])
def test_a_cycle_is_found_and_named(tmp_path, cycle_by):
    write(tmp_path, "low", '#include "low.h"\nint low_f(void) { return 1; }\n', "int low_f(void);\n")
    write(tmp_path, "high", '#include "high.h"\n#include "low.h"\nint high_f(void) { return low_f(); }\n',
          "int high_f(void);\n")
    assert check("--core", tmp_path).returncode == 0
    back = ('int high_f(void);\nint low_g(void) { return high_f(); }\n' if cycle_by == "call"
            else '#include "high.h"\nint low_g(void) { return 2; }\n')
    write(tmp_path, "low", '#include "low.h"\nint low_f(void) { return 1; }\n' + back)
    r = check("--core", tmp_path, "--graph")
    assert r.returncode == 1, r.stdout + r.stderr
    assert "cycle: high, low" in r.stdout and "low -> high" in r.stdout
