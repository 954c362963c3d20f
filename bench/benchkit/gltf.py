"""What a converter's .glb holds (meshes, primitives, materials, nodes, read
from its JSON chunk) and what the Khronos glTF-Validator says of it
(tools/validator, run once for a list of files)."""
import json
import os
import struct

from .measure import Failure, cmdline, tail
import subprocess


def contents(path):
    with open(path, "rb") as fh:
        magic, _, _ = struct.unpack("<4sII", fh.read(12))
        length, kind = struct.unpack("<I4s", fh.read(8))
        if magic != b"glTF" or kind != b"JSON":
            raise Failure("%s is not a binary glTF (.glb)" % path)
        doc = json.loads(fh.read(length))
    meshes = doc.get("meshes", [])
    return {"meshes": len(meshes), "primitives": sum(len(m.get("primitives", [])) for m in meshes),
            "materials": len(doc.get("materials", [])), "nodes": len(doc.get("nodes", [])),
            "bytes": os.path.getsize(path)}


def validate(repo, paths):
    """{path: {"errors", "warnings", "infos", "hints", "codes"}} for each .glb."""
    if not paths:
        return {}
    script = os.path.join(repo, "tools", "validator", "validate.mjs")
    argv = ["node", "--max-old-space-size=8192", script, "--json"] + list(paths)
    p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode not in (0, 1):  # 1: some file had a message, which is what we count
        raise Failure("the glTF validator failed (exit %d): %s\n%s" % (p.returncode, cmdline(argv), tail(p.stderr)))
    reports = json.loads(p.stdout)
    out = {}
    for path, rep in zip(paths, reports):
        i = rep["issues"]
        codes = sorted({m["code"] for m in i.get("messages", [])})
        out[path] = {"errors": i["numErrors"], "warnings": i["numWarnings"], "infos": i["numInfos"],
                     "hints": i["numHints"], "codes": codes}
    return out


def counts(v):
    """'0 / 0 / 2 / 0' (errors / warnings / infos / hints)."""
    return "%d / %d / %d / %d" % (v["errors"], v["warnings"], v["infos"], v["hints"])
