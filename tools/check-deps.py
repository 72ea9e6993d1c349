#!/usr/bin/env python3
"""The fresh-machine check: every file the build and the tests used comes from a Debian package
that tools/install-deps.sh installs.

After a build, it collects what was really used, not what happens to be installed:
  - every header a compile read (`ninja -t deps`, for build/ and, when present, build-fuzz/);
  - every library a link named (absolute paths and -lNAME in `ninja -t commands`) and every shared
    library the built executables load (`ldd`);
  - the programs the build and the tests run (compilers, cmake, ninja, ccache, make, openscad,
    python3), the Python modules the repository's scripts import, and the fonts the tests name
    (through fontconfig, as text() finds them).
Each file is mapped to its package with `dpkg -S`. A package is covered when it is in the install
list, or in the closure of the list's declared Depends and Pre-Depends (what apt-get install
--no-install-recommends brings; of alternatives `a | b` only the first counts, as apt picks it on
a fresh machine), or in the base system (Priority required, Essential, and their Depends: what a
minimal Debian 12 has). Recommends do not count: install-deps.sh does not install them. Python
modules that install-deps.sh installs with pip (the pins of thingicsg/requirements.txt and
python/requirements.txt, and what they require) are covered by that step.
Exits 1 naming each uncovered package and one file it provided.

    tools/check-deps.py [--build-dir build] [--deps-script tools/install-deps.sh]
"""
import argparse
import ast
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PROGRAMS = ["make", "clang", "clang++", "openscad", "fc-match", "Xvfb", "chromium", "help2man", "dpkg-deb",
            "dpkg-shlibdeps"]  # besides those CMakeCache.txt names


def run(args, cwd=None):
    return subprocess.run(args, cwd=cwd, capture_output=True, text=True).stdout


def listed_packages(script):
    """The words of the `packages=( ... )` array in install-deps.sh."""
    text = Path(script).read_text()
    m = re.search(r"^packages=\((.*?)^\)", text, re.S | re.M)
    if not m:
        sys.exit(f"check-deps: no packages=( ... ) list in {script}")
    body = "\n".join(line.split("#", 1)[0] for line in m.group(1).splitlines())
    return set(body.split())


def installed_fields():
    """Package -> (depends text, priority, essential, provides) for every installed package."""
    out = run(["dpkg-query", "-W", "-f=${Package}\t${db:Status-Abbrev}\t${Priority}\t${Essential}\t"
               "${Pre-Depends}, ${Depends}\t${Provides}\n"])
    fields = {}
    for line in out.splitlines():
        name, status, priority, essential, depends, provides = (line.split("\t") + [""] * 6)[:6]
        if status.startswith("ii"):
            fields[name] = (depends, priority, essential, provides)
    return fields


def first_alternatives(depends):
    """The package names of a Depends field, the first of each `a | b` group, without versions."""
    names = []
    for group in depends.split(","):
        first = group.split("|")[0].strip()
        if first:
            names.append(re.split(r"[\s(:]", first, 1)[0])
    return names


def closure(roots, fields):
    providers = {}
    for name, (_, _, _, provides) in fields.items():
        for p in first_alternatives(provides.replace("|", ",")):
            providers.setdefault(p, []).append(name)
    seen, todo = set(), list(roots)
    while todo:
        p = todo.pop()
        if p in seen:
            continue
        seen.add(p)
        if p in fields:
            todo.extend(first_alternatives(fields[p][0]))
        else:  # a virtual package: its installed providers
            todo.extend(providers.get(p, []))
    return seen


def source_dir(build):
    """The source folder a build folder was configured from (its CMakeCache.txt)."""
    m = re.search(r"^CMAKE_HOME_DIRECTORY:INTERNAL=(.*)$", (build / "CMakeCache.txt").read_text(), re.M)
    return Path(m.group(1)) if m else ROOT


def headers(build):
    files = set()
    for line in run(["ninja", "-C", str(build), "-t", "deps"]).splitlines():
        line = line.strip()
        if line.startswith("/") and "#" not in line:
            files.add(line)
    return files


def libraries(build):
    files = set()
    commands = run(["ninja", "-C", str(build), "-t", "commands"]).splitlines()
    for cmd in commands:
        if " -o " not in cmd or (" -c " in cmd):
            continue
        try:
            words = shlex.split(cmd)
        except ValueError:
            continue
        for w in words:
            if w.startswith("/") and re.search(r"\.(so(\.\d+)*|a)$", w):
                files.add(w)
            elif w.startswith("-l") and len(w) > 2:
                found = run(["c++", f"-print-file-name=lib{w[2:]}.so"]).strip()
                if found.startswith("/"):
                    files.add(found)
    for exe in build.rglob("*"):
        if exe.is_file() and os.access(exe, os.X_OK) and exe.suffix in ("",) and is_elf(exe):
            for line in run(["ldd", str(exe)]).splitlines():
                m = re.search(r"=> (/\S+)", line)
                if m:
                    files.add(m.group(1))
    return files


def is_elf(path):
    with open(path, "rb") as f:
        return f.read(4) == b"\x7fELF"


def cache_entries(build):
    text = (build / "CMakeCache.txt").read_text()
    return dict(re.findall(r"^([\w.-]+):[A-Z]+=(.*)$", text, re.M))


def test_python(build):
    """The interpreter the tests run: the one CMake found."""
    cache = cache_entries(build)
    return cache.get("Python3_EXECUTABLE") or cache.get("_Python3_EXECUTABLE") or "python3"


def programs(build):
    """The compilers, cmake, ninja and ccache the build used (CMakeCache.txt), the programs the
    tests run from PATH, and the real interpreter behind the tests' Python."""
    cache = cache_entries(build)
    files = {cache[k] for k in ("CMAKE_CXX_COMPILER", "CMAKE_C_COMPILER", "CMAKE_MAKE_PROGRAM", "CMAKE_COMMAND",
                                "CCACHE_PROGRAM", "PKG_CONFIG_EXECUTABLE") if cache.get(k, "").startswith("/")}
    for p in PROGRAMS:
        found = shutil.which(p)
        files.add(found if found else f"<missing program {p}>")
    real = run([test_python(build), "-c", "import sys; print(sys.executable)"]).strip()
    files.add(real if real else "<no python>")
    return files


def cmake_packages(build):
    """The files of the CMake package configurations the configure step found (CGAL_DIR, ...)."""
    files = set()
    for key, value in cache_entries(build).items():
        if key.endswith("_DIR") and value.startswith("/") and Path(value).is_dir():
            files.update(str(f) for f in Path(value).glob("*.cmake"))
    return files


def python_modules(python):
    """The files of the non-builtin modules that the scripts the tests run import (the ThingiCSG
    runner, its package and its tests, the Python module and its tests, the tools/ scripts
    run-tests.sh runs; the benchmarks are not tests). Imports inside functions count too (the runner imports Dask only when asked)."""
    names = set()
    scripts = (list(ROOT.glob("thingicsg/**/*.py")) + list(ROOT.glob("tests/thingicsg/*.py"))
               + list(ROOT.glob("tests/python/*.py")) + list(ROOT.glob("python/csgeval/*.py"))
               + [ROOT / "thingicsg" / "run", ROOT / "tools" / "check-deps.py"])
    local = {p.stem for p in scripts} | {"csgeval_regression", "csgeval"}
    for s in scripts:
        for node in ast.walk(ast.parse(s.read_text(), str(s))):
            if isinstance(node, ast.Import):
                found = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                found = [node.module]
            else:
                continue
            names.update(n.split(".")[0] for n in found if n.split(".")[0] not in local | {"__future__"})
    code = ("import importlib, sys\n"
            "for n in sys.argv[1:]:\n"
            "    m = importlib.import_module(n)\n"
            "    print(getattr(m, '__file__', None) or '')\n")
    out = subprocess.run([python, "-c", code, *sorted(names)], capture_output=True, text=True)
    if out.returncode:
        print(f"check-deps: a module the scripts import is missing:\n{out.stderr}", file=sys.stderr)
        return {"<missing python module>"}
    return {f for f in out.stdout.split() if f}


def pip_installed(python, requirements):
    """The files of the distributions install-deps.sh installs with pip: the pins of the
    requirements files (thingicsg/ and python/) and, recursively, what they require (their unconditional
    Requires-Dist, as pip resolves them). A module from any other pip install is not covered."""
    code = r"""
import importlib.metadata as md, re, sys
todo = [l.split("#")[0].strip().split("==")[0] for f in sys.argv[1:] for l in open(f)]
seen = set()
while todo:
    name = re.sub(r"[-_.]+", "-", todo.pop()).lower()
    if not name or name in seen:
        continue
    seen.add(name)
    try:
        dist = md.distribution(name)
    except md.PackageNotFoundError:
        continue
    for f in dist.files or []:
        print(dist.locate_file(f))
    for req in dist.requires or []:
        if ";" in req and "extra" in req.split(";", 1)[1]:
            continue
        todo.append(re.match(r"[A-Za-z0-9_.-]+", req).group(0))
"""
    out = subprocess.run([python, "-c", code, *map(str, requirements)], capture_output=True, text=True)
    return {os.path.realpath(f) for f in out.stdout.splitlines() if f}


def fonts():
    """The files fontconfig gives for the font names the tests use (and the default)."""
    names = {"", "Liberation Sans"}
    for src in list(ROOT.glob("tests/**/*.cpp")) + list(ROOT.glob("tests/**/*.scad")):
        for m in re.finditer(r"(Liberation (?:Sans|Serif|Mono)|DejaVu Sans(?: Mono)?)(:style=\w+)?", src.read_text()):
            names.add(m.group(0))
    files = set()
    for n in names:
        f = run(["fc-match", "--format=%{file}", n]).strip()
        files.add(f if f else f"<no font for '{n}'>")
    return files


def file_owners():
    """Every installed file -> its package, from dpkg's file lists (what `dpkg -S` reads, once)."""
    owners = {}
    for lst in Path("/var/lib/dpkg/info").glob("*.list"):
        pkg = lst.stem.split(":")[0]
        for line in lst.read_text(errors="replace").splitlines():
            owners.setdefault(line, pkg)
    return owners


def package_of(path, owners):
    """The package that installed `path` (as `dpkg -S`; merged /usr: tries the path, its real path,
    and the other half of /lib vs /usr/lib)."""
    if path.startswith("<"):
        return None
    candidates = [path, os.path.realpath(path), os.path.normpath(path)]
    for c in list(candidates):
        if c.startswith(("/usr/lib/", "/usr/bin/", "/usr/sbin/")):
            candidates.append(c[4:])
        elif c.startswith(("/lib/", "/bin/", "/sbin/", "/lib64/")):
            candidates.append("/usr" + c)
    for c in candidates:
        if c in owners:
            return owners[c]
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-dir", default=str(ROOT / "build"))
    ap.add_argument("--deps-script", default=str(ROOT / "tools" / "install-deps.sh"))
    args = ap.parse_args()
    builds = [Path(args.build_dir)] + [d for d in [ROOT / "build-fuzz"] if (d / "build.ninja").exists()]
    if not (builds[0] / "build.ninja").exists():
        sys.exit(f"check-deps: {builds[0]} has no build.ninja: build first")

    used = {}  # file -> what used it
    for b in builds:
        for f in headers(b):
            used.setdefault(f, f"a header compiled in {b.name}/")
        for f in libraries(b):
            used.setdefault(f, f"a library linked or loaded in {b.name}/")
    for f in cmake_packages(builds[0]):
        used.setdefault(f, "a CMake package configuration the configure step found")
    for f in programs(builds[0]):
        used.setdefault(f, "a program the build or the tests run")
    python = test_python(builds[0])
    for f in python_modules(python):
        used.setdefault(f, "a Python module the scripts import")
    from_pip = pip_installed(python, [ROOT / "thingicsg" / "requirements.txt", ROOT / "python" / "requirements.txt"])
    for f in fonts():
        used.setdefault(f, "a font the tests use")

    project_dirs = {ROOT, *(b.resolve() for b in builds), *(source_dir(b) for b in builds)}
    fields = installed_fields()
    listed = listed_packages(args.deps_script)
    base = [p for p, (_, prio, ess, _) in fields.items() if prio == "required" or ess == "yes"] + ["apt"]
    covered = closure(listed, fields) | closure(base, fields)
    uncovered, owners, packages = {}, file_owners(), set()
    for f in sorted(used):
        if any(f.startswith(str(d) + "/") for d in project_dirs) or os.path.realpath(f) in from_pip:
            continue
        pkg = package_of(f, owners)
        packages.add(pkg)
        if pkg is None:  # installed by hand (/usr/local, pip, a copied file): a fresh machine lacks it
            uncovered.setdefault(f"<no package> {f}", used[f])
        elif pkg not in covered:
            uncovered.setdefault(pkg, f"{f} ({used[f]})")
    if uncovered:
        print(f"check-deps: FAILED: {len(uncovered)} package(s) used by the build or the tests are not "
              f"installed by {os.path.relpath(args.deps_script, ROOT)} (nor a Depends of a listed package):",
              file=sys.stderr)
        for pkg, example in sorted(uncovered.items()):
            print(f"  {pkg}: {example}", file=sys.stderr)
        return 1
    print(f"check-deps: {len(used)} used files, {len(packages - {None})} packages, all installed by the "
          f"{len(listed)} listed packages")
    return 0


if __name__ == "__main__":
    sys.exit(main())
