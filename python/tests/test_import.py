"""An interpreter without NumPy gets told what is missing and how to fix it, not "initialization failed"."""
import subprocess
import sys


def test_import_without_numpy_names_it_and_the_fixes():
    # None in sys.modules makes `import numpy` fail as on an interpreter without it (pyenv's, a bare venv).
    done = subprocess.run([sys.executable, "-c", "import sys; sys.modules['numpy'] = None; import polarscan"],
                          capture_output=True, text=True, check=False)
    assert done.returncode == 1
    message = done.stderr.strip().splitlines()[-1]
    assert message.startswith("ImportError: polarscan needs NumPy: import numpy failed (ModuleNotFoundError: import of "
                              "numpy halted; None in sys.modules)"), done.stderr
    assert f"This is {sys.executable}" in message
    for fix in ("install NumPy for this interpreter", "-DPython3_EXECUTABLE=" + sys.executable, "pip install"):
        assert fix in message, message
