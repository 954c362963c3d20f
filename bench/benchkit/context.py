"""The state one bench/run shares among its benchmarks: options, the copied
binaries, the generated inputs, the recorder, and what each benchmark
reports (tables for a person, targets judged, raw figures for the JSON)."""
import os
import subprocess

from .measure import NOT_MEASURABLE, Failure, Recorder, cmdline


class Bench:
    def __init__(self, args, repo, build, work, log):
        self.args, self.repo, self.build, self.work, self.log = args, repo, build, work, log
        self.bench_dir = os.path.join(repo, "bench")
        self.quick, self.dry = args.quick, args.dry_run
        self.rec = Recorder(work, cwd=work)
        self.bin = {}          # stem -> copied binary
        self.targets = []      # judged (or, in a dry run, only computed) targets
        self.sections = []     # (suite, title, markdown lines)
        self.suites = {}       # suite -> raw figures for the JSON
        self.plots = []        # paths of the plots written
        self.versions = {}     # tool -> version (machine.tool_versions)
        self.obj2gltf = os.path.join(self.bench_dir, "node_modules", ".bin", "obj2gltf")
        self.clean_glb = []    # validator counts of every gdl2gltf .glb written
        self._inputs = {}
        self.triangles = {}    # generated input -> its triangle count

    # How many runs and how large: the full run, --quick, and --dry-run
    # (tiny inputs, every command once, so that CTest can run it).
    def runs(self, full=5, quick=3):
        if self.dry:
            return 1
        if self.args.runs:
            return self.args.runs
        return quick if self.quick else full

    def pick(self, full, quick, dry):
        return dry if self.dry else quick if self.quick else full

    def path(self, name):
        return os.path.join(self.work, name)

    def terrain(self, triangles, mesh, normals=False, obj=False, texture=None):
        """A gdl_terrain_gen terrain (and its OBJ twin), generated once per run;
        `texture`: set it (from models/aquarobot/textures.gdl, which the GDL
        then needs as a --library) under a 1 m texgen, and give the OBJ the
        same coordinates."""
        tex = "_tex" if texture else ""
        tag = "%s%s%s_%d" % (mesh, "_n" if normals else "", tex, triangles)
        gdl = self.path(tag + ".gdl")
        twin = "_quads" if mesh == "quads" else ""  # the triangle forms share one OBJ
        objp = self.path("terrain%s%s%s_%d.obj" % (twin, "_n" if normals else "", tex, triangles)) if obj else None
        if tag not in self._inputs or (obj and not os.path.exists(objp)):
            argv = [self.bin["gdl_terrain_gen"], "-t", triangles, "--mesh", mesh, "-o", gdl]
            if normals:
                argv.append("-n")
            if texture:
                argv += ["--texture", texture]
            if obj:
                argv += ["--obj", objp]
            said = self.helper(argv, "generating %s" % os.path.basename(gdl))
            self._inputs[tag] = gdl
            self.triangles[gdl] = int(said.split()[0])  # "N triangles, ..." (a square grid's count)
            if objp:
                self.triangles[objp] = self.triangles[gdl]
        return gdl, objp

    def helper(self, argv, what):
        """Runs an untimed helper in the work directory; Failure if it fails."""
        p = subprocess.run([str(a) for a in argv], cwd=self.work, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
        if p.returncode != 0:
            raise Failure("%s failed (exit %d): %s\n%s" % (what, p.returncode, cmdline(argv), p.stdout[-2000:]))
        return p.stdout

    def target(self, suite, name, value, op, bound, unit="x", **extra):
        """Records a target; judged unless this is a dry run. A value of None
        (measure.ratio's "not measurable") is shown as such and, in a judged
        run, is not a target met: nothing was measured that meets it."""
        if value is None:
            shown = "%g..%g%s" % (bound[0], bound[1], unit) if op == "in" else "%s %g%s" % (op, bound, unit)
            self.targets.append(dict({"suite": suite, "name": name, "value": None, "unit": unit, "target": shown,
                                      "pass": None if self.dry else False, "status": NOT_MEASURABLE}, **extra))
            return
        if op == "in":
            ok = bound[0] <= value <= bound[1]
            shown = "%g..%g%s" % (bound[0], bound[1], unit)
        else:
            ok = {">=": value >= bound, "<=": value <= bound, ">": value > bound, "=": value == bound}[op]
            shown = "%s %g%s" % (op, bound, unit)
        self.targets.append(dict({"suite": suite, "name": name, "value": value, "unit": unit,
                                  "target": shown, "pass": None if self.dry else bool(ok)}, **extra))

    def section(self, suite, title, lines):
        self.sections.append((suite, title, lines))


def table(header, rows, right=None):
    """A Markdown table; columns listed in `right` (indices) are right-aligned."""
    right = set(range(1, len(header))) if right is None else set(right)
    out = ["| " + " | ".join(header) + " |",
           "|" + "|".join("---:" if i in right else "---" for i in range(len(header))) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return out


def f(x, digits=2):
    return "-" if x is None else "%.*f" % (digits, x)


def fr(x, digits=2):
    """A ratio's cell: measure.ratio's None is "not measurable", not "-"."""
    return NOT_MEASURABLE if x is None else "%.*f" % (digits, x)


def mb(path):
    return os.path.getsize(path) / 1e6
