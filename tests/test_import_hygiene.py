"""The core and the simulation stay headless: importing them never pulls in textual."""

import subprocess
import sys

CODE = """
import importlib, pkgutil, sys
import core, sim
names = []
for pkg in (core, sim):
    names.append(pkg.__name__)
    names += [m.name for m in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + ".")]
for name in names:
    importlib.import_module(name)
    if "textual" in sys.modules:
        print(name)
        sys.exit(1)
print(len(names))
"""


def test_core_and_sim_never_import_textual() -> None:
    proc = subprocess.run([sys.executable, "-c", CODE], capture_output=True, text=True)
    assert proc.returncode == 0, f"textual imported by {proc.stdout.strip()}\n{proc.stderr[-2000:]}"
    assert int(proc.stdout.strip()) >= 2
