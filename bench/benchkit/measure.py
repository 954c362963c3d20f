"""Timed runs of commands, as the shell scripts before bench/run made them.

Each run is one command under /usr/bin/time: wall time from a monotonic clock
around it (microseconds; time's %e has 10 ms, too coarse for `cat`), CPU time
(%U + %S) and peak RSS (%M). The command is not started from Python directly
because a child forked from this process inherits its resident pages, and
Linux keeps that peak across exec: every command would seem to take Python's
~45 MiB. CPU time is kept beside wall time because it depends much less on
what the other core is doing; targets are judged on wall time, as the issues
state them.
"""
import os
import shlex
import statistics
import subprocess
import time


TIME = "/usr/bin/time"  # GNU time, Debian package 'time' (tools/setup-deps.sh)


class Failure(Exception):
    """A set-up or run error: a command failed, a tool or input is missing.
    The message says what failed and, where known, how to mend it."""


def cmdline(argv):
    return " ".join(shlex.quote(str(a)) for a in argv)


def run_checked(argv, cwd=None, what=None, timeout=None, env=None):
    """Runs a helper command (not timed); returns its stdout. Failure on error."""
    try:
        p = subprocess.run([str(a) for a in argv], cwd=cwd, env=env, timeout=timeout,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    except FileNotFoundError:
        raise Failure("%s: '%s' not found" % (what or "command", argv[0])) from None
    except subprocess.TimeoutExpired:
        raise Failure("%s timed out after %d s: %s" % (what or "command", timeout, cmdline(argv))) from None
    if p.returncode != 0:
        raise Failure("%s failed (exit %d): %s\n%s" % (what or "command", p.returncode, cmdline(argv),
                                                     tail(p.stderr or p.stdout)))
    return p.stdout


def tail(text, lines=20):
    return "\n".join("    " + l for l in text.rstrip().splitlines()[-lines:])


class Series:
    """Every run of one command: its label, argv, input and output sizes."""

    def __init__(self, name, label, argv, **info):
        self.name, self.label, self.argv, self.info = name, label, [str(a) for a in argv], info
        self.runs = []

    def median(self, key):
        return statistics.median(r[key] for r in self.runs)

    @property
    def wall(self):
        return self.median("wall_s")

    @property
    def cpu(self):
        return self.median("cpu_s")

    @property
    def rss(self):
        return self.median("peak_rss_mib")

    def to_json(self):
        out = {"label": self.label, "command": cmdline(self.argv), "runs": self.runs}
        if self.runs:
            out["median"] = {k: self.median(k) for k in ("wall_s", "cpu_s", "peak_rss_mib")}
        out.update(self.info)
        return out


class Recorder:
    """Runs commands and keeps each one's runs in a Series under its name."""

    def __init__(self, work, cwd):
        self.work, self.cwd = work, cwd
        self.series = {}

    def series_for(self, name, label, argv, **info):
        if name not in self.series:
            self.series[name] = Series(name, label, argv, **info)
        return self.series[name]

    def measure(self, name, label, argv, output=None, **info):
        """One timed run of argv (stdout discarded). `output`, when given, is a
        file the command must write: its size is recorded, then it is removed
        unless the caller keeps it (returns its path)."""
        s = self.series_for(name, label, argv, **info)
        if output and os.path.exists(output):
            os.remove(output)
        err_path, time_path = os.path.join(self.work, "stderr.out"), os.path.join(self.work, "time.out")
        with open(err_path, "wb") as err:
            t0 = time.perf_counter()
            p = subprocess.run([TIME, "-o", time_path, "-f", "%M %U %S"] + s.argv, cwd=self.cwd,
                               stdout=subprocess.DEVNULL, stderr=err)
            t1 = time.perf_counter()
        with open(err_path, encoding="utf-8", errors="replace") as fh:
            err_text = fh.read()
        try:
            with open(time_path) as fh:
                rss_kib, user, system = fh.read().split("\n")[-2].split()
        except (OSError, ValueError, IndexError):
            rss_kib = None
        if p.returncode != 0 or rss_kib is None:
            raise Failure("'%s' failed (exit %d):\n%s" % (cmdline(s.argv), p.returncode, tail(err_text)))
        run = {"wall_s": round(t1 - t0, 6), "cpu_s": round(float(user) + float(system), 3),
               "peak_rss_mib": round(int(rss_kib) / 1024, 2)}
        if output:
            path = output if os.path.isabs(output) else os.path.join(self.cwd, output)
            if not os.path.exists(path) or os.path.getsize(path) == 0:
                raise Failure("'%s' wrote no %s" % (cmdline(s.argv), output))
            run["output_bytes"] = os.path.getsize(path)
        s.runs.append(run)
        return run


def warm_cache(paths):
    """Reads every input once, so that no timed run pays for the disk."""
    buf = bytearray(1 << 20)
    for p in paths:
        with open(p, "rb", buffering=0) as f:
            while f.readinto(buf):
                pass


# The step of each meter bench/run reads: wall time is rounded to microseconds,
# GNU time gives CPU time (%U, %S) in 10 ms steps and peak RSS (%M) in KiB.
WALL_S, CPU_S, RSS_MIB = 1e-6, 0.01, 1 / 1024
EXACT = 0  # the resolution of a count or a size: never too small to divide by
NOT_MEASURABLE = "not measurable"


def ratio(num, den, resolution, num_resolution=None):
    """num ÷ den, or None ("not measurable") when den is below `resolution`,
    the step of the clock or meter that measured it: a tiny input's CPU time
    reads 0.00 s at GNU time's 10 ms, which says nothing of the ratio. A
    numerator read by the same meter (the default; EXACT for a count or a
    size) is not measurable below it either: it bounds the ratio, no more.
    Every division by a measured figure in bench/ goes through here."""
    num_resolution = resolution if num_resolution is None else num_resolution
    if num is None or den is None or den != den or num != num:
        return None
    if abs(den) < resolution or den == 0 or abs(num) < num_resolution:
        return None
    return num / den


def as_json(r):
    """A ratio for the JSON: the number, or "not measurable"."""
    return NOT_MEASURABLE if r is None else r
