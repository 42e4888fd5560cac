"""Running OpenFOAM's tools and reading/writing the few ASCII files the drivers need.

Debian's `openfoam` package puts its executables in /usr/bin and its libraries in /usr/lib; they only
need WM_PROJECT_DIR to find etc/controlDict. Everything here writes ASCII at full precision so that the
C++ side (sphToFoam) and the checks can read it.
"""

import os
import re
import shutil
import subprocess

import numpy as np

FOAM_DIR = "/usr/share/openfoam"


class FoamError(Exception):
    """An OpenFOAM tool failed or wrote something unexpected; the message says which and where the log is."""


def env():
    e = dict(os.environ)
    e.setdefault("WM_PROJECT_DIR", FOAM_DIR)
    e["PWD"] = os.getcwd()  # OpenFOAM warns when PWD is stale (as under ctest, which changes directory)
    return e


def require(tool):
    if shutil.which(tool) is None:
        raise FoamError(f"{tool}: not found on PATH (install Debian's 'openfoam' package: setup/install-deps.sh)")


def run(tool, case, *args, log=None, quiet=True):
    """Runs `tool -case CASE args...`, its output in CASE/log.<tool> (or `log`); FoamError on failure."""
    require(tool)
    log = log or os.path.join(case, f"log.{tool}")
    with open(log, "w") as f:
        r = subprocess.run([tool, "-case", case, *args], stdout=f, stderr=subprocess.STDOUT, env=env())
    text = open(log).read()
    if r.returncode != 0 or "FOAM FATAL" in text:
        tail = "\n".join(text.splitlines()[-25:])
        raise FoamError(f"{tool} failed (exit {r.returncode}), log {log}:\n{tail}")
    if not quiet:
        print(text)
    return text


def header(cls, obj, location=None):
    loc = f'    location    "{location}";\n' if location else ""
    return (
        "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
        f"    class       {cls};\n{loc}    object      {obj};\n}}\n\n"
    )


def write_dict(path, body, cls="dictionary", location=None):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(header(cls, os.path.basename(path), location) + body.strip() + "\n")


def vec(v):
    return "(" + " ".join(repr(float(x)) for x in v) + ")"


# --- the boundary file: a list of named dictionaries of flat entries --------------------------------

_TOKEN = re.compile(r'//[^\n]*|/\*.*?\*/|"[^"]*"|[(){};]|[^\s(){};"]+', re.S)


def read_boundary(case):
    """[(name, [(key, value text)])] of constant/polyMesh/boundary, in file order."""
    path = os.path.join(case, "constant", "polyMesh", "boundary")
    toks = [t for t in _TOKEN.findall(open(path).read()) if not t.startswith(("//", "/*"))]
    i = 0
    if toks and toks[0] == "FoamFile":
        i = toks.index("}") + 1
    n = int(toks[i])
    i += 2  # count and '('
    patches = []
    for _ in range(n):
        name = toks[i]
        i += 2  # name and '{'
        entries = []
        while toks[i] != "}":
            key = toks[i]
            j = toks.index(";", i)
            entries.append((key, " ".join(toks[i + 1 : j]).replace("( ", "(").replace(" )", ")")))
            i = j + 1
        patches.append((name, entries))
        i += 1
    return patches


def write_boundary(case, patches):
    body = [f"{len(patches)}", "("]
    for name, entries in patches:
        body.append(f"    {name}\n    {{")
        body += [f"        {k:<15} {v};" for k, v in entries]
        body.append("    }")
    body.append(")")
    write_dict(os.path.join(case, "constant", "polyMesh", "boundary"), "\n".join(body), "polyBoundaryMesh",
               "constant/polyMesh")


def set_entry(entries, key, value):
    """entries with `key` set to value (replaced in place, or added before nFaces)."""
    out = [(k, value if k == key else v) for k, v in entries]
    if key not in [k for k, _ in entries]:
        at = [k for k, _ in out].index("nFaces")
        out.insert(at, (key, value))
    return out


# --- fields --------------------------------------------------------------------------------------------

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def read_internal_field(path):
    """The internalField of an ASCII vol field: (n,) scalars or (n, 3) vectors (uniform ones as one row)."""
    text = open(path).read()
    m = re.search(r"internalField\s+(uniform|nonuniform)\s+", text)
    if not m:
        raise FoamError(f"{path}: no internalField")
    rest = text[m.end() :]
    if m.group(1) == "uniform":
        v = rest[: rest.index(";")].strip("() \n")
        return np.array([float(x) for x in v.split()])
    lm = re.match(r"List<(\w+)>\s*(\d+)\s*\(", rest)
    if not lm:
        raise FoamError(f"{path}: internalField is not an ASCII List")
    n = int(lm.group(2))
    body = rest[lm.end() :]
    values = np.array([float(x) for x in re.findall(_NUM, body[: _list_end(body)])])
    if lm.group(1) == "vector":
        values = values.reshape(-1, 3)
    if len(values) != n:
        raise FoamError(f"{path}: internalField has {len(values)} values, the header says {n}")
    return values


def _list_end(body):
    depth = 1
    for k, ch in enumerate(body):
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
            if depth == 0:
                return k
    raise FoamError("unterminated list")


def read_points(case):
    """(n, 3) points of constant/polyMesh/points (ASCII)."""
    path = os.path.join(case, "constant", "polyMesh", "points")
    text = open(path).read()
    text = text[text.index("}", text.index("FoamFile")) + 1 :] if "FoamFile" in text else text
    text = re.sub(r"//[^\n]*|/\*.*?\*/", " ", text, flags=re.S)
    m = re.search(r"(\d+)\s*\(", text)
    if not m:
        raise FoamError(f"{path}: no point list")
    n = int(m.group(1))
    values = np.array([float(x) for x in re.findall(_NUM, text[m.end() : m.end() + _list_end(text[m.end() :])])])
    if len(values) != 3 * n:
        raise FoamError(f"{path}: {len(values) // 3} points, the list says {n}")
    return values.reshape(n, 3)


def time_dirs(case):
    """Time directory names of a case, in time order (0 included)."""
    out = []
    for d in os.listdir(case):
        try:
            out.append((float(d), d))
        except ValueError:
            pass
    return [d for _, d in sorted(out)]


def latest_time(case):
    t = time_dirs(case)
    if not t:
        raise FoamError(f"{case}: no time directory")
    return t[-1]
