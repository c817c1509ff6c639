"""The layer check catches what it must: a tree laid out by the real table, first clean
(exit 0), then with one wrong-way include planted in each direction the table forbids
(exit 1, naming the file and line), and an include of a file in no module."""
import pathlib
import shutil
import subprocess
import sys
import tempfile

check, table = sys.argv[1], pathlib.Path(sys.argv[2])


def run(root):
    r = subprocess.run([sys.executable, check, "--root", str(root)], capture_output=True, text=True)
    return r.returncode, r.stdout


def tree(root, extra):
    (root / "cmake").mkdir(parents=True)
    shutil.copy(table, root / "cmake" / "layers.txt")
    files = {
        "firmware/math/scalar.hpp": "#include <cmath>\n",
        "firmware/io/command.hpp": '#include "firmware/math/scalar.hpp"\n',
        "firmware/control/core.hpp": '#include "firmware/io/command.hpp"\n',
        "hal/hal.hpp": '#include "firmware/control/core.hpp"\n',
        "host_sim/app.cpp": '#include "hal/hal.hpp"\n',
    }
    files.update(extra)
    for rel, text in files.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text(text)


failures = []
with tempfile.TemporaryDirectory() as d:
    tree(pathlib.Path(d) / "clean", {})
    code, out = run(pathlib.Path(d) / "clean")
    if code != 0:
        failures.append(f"clean tree refused: {out}")
cases = {
    "firmware -> hal": ("firmware/io/status.hpp", '#include "hal/hal.hpp"\n', "io may not include hal"),
    "math -> control": ("firmware/math/pose.hpp", '\n#include "firmware/control/core.hpp"\n',
                        "math may not include control"),
    "control -> measures": ("firmware/control/x.hpp", '#include "firmware/measures/m.hpp"\n',
                            "control may not include measures"),
    "hal -> host_sim": ("hal/linux/udp.hpp", '#include "host_sim/app.hpp"\n',
                        "hal may not include host_sim"),
    "firmware -> tests": ("firmware/kinematics/k.hpp", '#include "tests/support/x.hpp"\n',
                          "in no module"),
    "angle brackets": ("firmware/io/s.hpp", "#include <hal/hal.hpp>\n", "use quotes"),
    "relative path": ("firmware/io/r.hpp", '#include "../../hal/hal.hpp"\n', "relative include"),
    "file in no module": ("firmware/loose.hpp", "#include <array>\n", "in no module"),
    "other extension": ("firmware/math/impl.ipp", '#include "firmware/control/core.hpp"\n',
                        "math may not include control"),
}
for what, (rel, text, expect) in cases.items():
    with tempfile.TemporaryDirectory() as d:
        root = pathlib.Path(d)
        tree(root, {rel: text, "firmware/measures/m.hpp": "", "tests/support/x.hpp": ""})
        code, out = run(root)
        line = "2" if text.startswith("\n") else "1"
        where = f"{rel}:" if what == "file in no module" else f"{rel}:{line}:"
        if code != 1 or expect not in out or where not in out:
            failures.append(f"{what}: exit {code}, output: {out!r}")
for f in failures:
    print("FAIL", f)
print(f"{len(cases) + 1 - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
