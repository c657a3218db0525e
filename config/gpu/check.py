"""The prepared device check: everything a GPU machine is asked in one short sitting, within a
budget, each step under its own timeout, all output under $OUT, summary.json first.

Run from the repository root on the GPU machine (config/gpu/check.sh wraps it):
    OUT=/some/dir python3 config/gpu/check.py            # BUDGET=540 s by default
Knobs (environment): OUT, BUDGET (seconds), WHEELS (default .whl: the wheels the GPU image
lacks, config/gpu/wheels.txt, fetched here beforehand with config/gpu/wheels.sh and carried
along), SITE (where they are installed, default /tmp/site, put on PYTHONPATH for every later
step), SKIP (step names to leave out, e.g. "install tests"), STEPS (the profile's steps, default
300), PROFILE_SCENE (a scene for the profile instead of case B at the paper's settings) and
PROFILE_ARGS (more arguments of `python -m solver.devicecheck profile`: --warmup N, --set K=V)
and CAPS (steps' caps replaced, e.g. "profile=600": numba-cuda's simulator runs a thread as a
Python thread, a hundred times slower than the device the caps are sized for).

Steps (name, cap in seconds, what it writes):
  info     20   info.log: nvidia-smi, python, cores, memory
  install  120  install.log: the carried wheels into SITE (no index: the machine reaches no
                network); the image brings numba, numba-cuda and its CUDA toolkit
  smoke    90   smoke.json: numba-cuda alone (python -m solver.devicecheck smoke). When no kernel
                runs (exit 3) and WHEELS/cu130/ holds the CUDA 13.0 toolkit wheels (the pins of
                config/gpu/requirements.txt for driver 580), they are installed and smoke retried
  tests    150  tests.log, cuda_tests.xml: the CUDA equivalence tests on the device
  bench    120  bench.json: python -m solver bench --backend cuda --json
  profile  150  profile.json: case B at the paper's settings, per operator, launches and
                transfers per step, sample and checkpoint cost (python -m solver.devicecheck)
summary.json is written before the first step and rewritten after each: the plan, the budget,
every step's status (ok, failed rc=N, timeout, skipped: budget / SKIP) and seconds, and the
headline numbers read from the steps' files. Standard library only: it runs before the install.
"""
from __future__ import annotations

import json
import os
import platform
import shlex
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path.cwd()
STEPS = [("info", 20), ("install", 120), ("smoke", 90), ("tests", 150), ("bench", 120), ("profile", 150)]
MIN_LEFT = 25  # a step is not started with fewer seconds than this left of the budget


class Check:
    def __init__(self, out: Path, budget: float, skip=(), clock=time.monotonic, caps: dict | None = None):
        self.out, self.budget, self.skip, self.clock = Path(out), float(budget), set(skip), clock
        self.caps = dict(caps or {})
        unknown = set(self.caps) - {n for n, _ in STEPS} - {"install_cu130", "smoke_cu130"}
        if unknown:
            raise SystemExit(f"CAPS: unknown step(s) {sorted(unknown)}; the steps are {[n for n, _ in STEPS]}")
        self.t0 = clock()
        self.summary = {"started": time.strftime("%Y-%m-%d %H:%M:%S %Z"), "budget_s": self.budget,
                        "root": str(ROOT), "host": platform.node(), "python": sys.version.split()[0],
                        "plan": [{"name": n, "cap_s": c} for n, c in STEPS], "steps": [], "headline": {}}
        self.out.mkdir(parents=True, exist_ok=True)
        self.write()

    def left(self) -> float:
        return self.budget - (self.clock() - self.t0)

    def write(self):
        path = self.out / "summary.json"
        tmp = path.with_suffix(".json.tmp")
        tmp.write_text(json.dumps(self.summary, indent=1, default=str))
        os.replace(tmp, path)

    def step(self, name: str, cap: float, cmd: list[str], env=None, stdout_to: str | None = None) -> int | None:
        """Run cmd under min(cap, what is left less 5 s); its output to OUT/name.log (stdout to
        OUT/stdout_to when given). Returns its exit code, None when skipped."""
        cap = self.caps.get(name, cap)
        entry = {"name": name, "cap_s": cap}
        left = self.left() - 5
        if name in self.skip:
            entry["status"] = "skipped: SKIP"
        elif left < MIN_LEFT:
            entry["status"] = f"skipped: budget ({left:.0f} s left)"
        if "status" in entry:
            self.summary["steps"].append(entry)
            self.write()
            return None
        timeout = min(cap, left)
        entry.update(timeout_s=round(timeout, 1), command=" ".join(cmd))
        t = self.clock()
        log = open(self.out / f"{name}.log", "w")
        out = open(self.out / stdout_to, "w") if stdout_to else log
        try:
            rc = subprocess.run(cmd, cwd=ROOT, env={**os.environ, **(env or {})}, stdout=out, stderr=log,
                                timeout=timeout).returncode
            entry["status"] = "ok" if rc == 0 else f"failed rc={rc}"
        except subprocess.TimeoutExpired:
            rc = 124
            entry["status"] = f"timeout after {timeout:.0f} s"
        except OSError as exc:
            rc = 127
            entry["status"] = f"failed: {exc}"
        finally:
            log.close()
            if stdout_to:
                out.close()
        entry["seconds"] = round(self.clock() - t, 1)
        self.summary["steps"].append(entry)
        self.write()
        return rc

    def headline(self):
        """The numbers worth reading first, from the steps' files where they were written."""
        h = {}
        for name, keys in (("smoke.json", ("device", "kernel_runs", "float64_atomics", "launch", "transfer")),
                           ("profile.json", ("step_s", "operators_s_per_step", "per_step", "sample_s", "checkpoint_s"))):
            try:
                d = json.loads((self.out / name).read_text())
                h.update({f"{name.split('.')[0]}.{k}": d[k] for k in keys if k in d})
            except (OSError, ValueError):
                pass
        try:
            b = json.loads((self.out / "bench.json").read_text())
            h["bench.bandwidth_GBps"] = b.get("bandwidth_GBps")
            h["bench.fluid"] = b.get("fluid")
            h["bench.paper_coupled_step_s"] = b.get("rungs", {}).get("paper", {}).get("coupled_step_s")
        except (OSError, ValueError, AttributeError):
            pass
        self.summary["headline"] = h
        self.write()


def machine_info_cmd() -> list[str]:
    script = ("nvidia-smi || echo 'no nvidia-smi'; nvidia-smi --query-gpu=name,memory.total,driver_version,"
              "clocks.max.sm,clocks.max.mem,mig.mode.current --format=csv || true; "
              f"{sys.executable} --version; nproc; free -g | head -2; df -h . | tail -1")
    return ["bash", "-c", script]


def install_cmd(wheels: Path, site: Path) -> list[str]:
    """Install the wheels in `wheels` (not its subfolders) into `site`, offline; without any, say
    which of the imports the steps need are missing."""
    script = (f"set -e; if ls {wheels}/*.whl >/dev/null 2>&1; then {sys.executable} -m pip install -q --no-index "
              f"--no-deps --no-compile --no-cache-dir --upgrade --target {site} {wheels}/*.whl; "
              f"else echo 'no wheels in {wheels}'; fi; "
              f"PYTHONPATH={site} {sys.executable} -c 'import numba_cuda, numba, xarray, netCDF4, yaml, jsonschema, "
              f"tqdm, pytest; print(\"imports ok\")'")
    return ["bash", "-c", script]


def parse_caps(text: str) -> dict:
    """"name=seconds name=seconds" -> {name: seconds}; a malformed entry is refused by name."""
    caps = {}
    for item in text.split():
        name, _, value = item.partition("=")
        try:
            caps[name] = float(value)
        except ValueError:
            raise SystemExit(f"CAPS: {item!r} is not name=seconds (e.g. profile=600)") from None
        if not caps[name] > 0:
            raise SystemExit(f"CAPS: {name}'s cap must be > 0 seconds, got {value}")
    return caps


def main() -> int:
    out = Path(os.environ.get("OUT") or ROOT / "device_out")
    c = Check(out, float(os.environ.get("BUDGET", "540")), os.environ.get("SKIP", "").split(),
              caps=parse_caps(os.environ.get("CAPS", "")))
    wheels = Path(os.environ.get("WHEELS") or ROOT / ".whl")
    site = Path(os.environ.get("SITE") or "/tmp/site")
    env = {"PYTHONPATH": os.pathsep.join([str(site), str(ROOT), os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep),
           "PYTHONUNBUFFERED": "1"}
    py = sys.executable
    c.step("info", 20, machine_info_cmd())
    c.step("install", 120, install_cmd(wheels, site))
    rc = c.step("smoke", 90, [py, "-m", "solver.devicecheck", "smoke", str(out)], env=env)
    if rc == 3 and list((wheels / "cu130").glob("*.whl")):  # no kernel ran: the driver-580 toolkit, once
        c.step("install_cu130", 120, install_cmd(wheels / "cu130", site))
        c.step("smoke_cu130", 90, [py, "-m", "solver.devicecheck", "smoke", str(out)], env=env)
    c.step("tests", 150, [py, "-m", "pytest", "tests/cuda_sim", "-q", "-x", "-p", "no:cacheprovider",
                          "--junitxml", str(out / "cuda_tests.xml"),
                          "-W", "default::numba.cuda.core.errors.NumbaPerformanceWarning"],
           env={**env, "DERKSEN_CUDA_TESTS": "1"})
    c.step("bench", 120, [py, "-m", "solver", "bench", "--backend", "cuda", "--json"], env=env, stdout_to="bench.json")
    cmd = [py, "-m", "solver.devicecheck", "profile", str(out), "--steps", os.environ.get("STEPS", "300")]
    if os.environ.get("PROFILE_SCENE"):
        cmd += ["--scene", os.environ["PROFILE_SCENE"]]
    cmd += shlex.split(os.environ.get("PROFILE_ARGS", ""))
    c.step("profile", 150, cmd, env=env)
    c.headline()
    print(json.dumps(c.summary, indent=1, default=str))
    return 0


if __name__ == "__main__":
    sys.exit(main())
