#!/usr/bin/env python3
"""A hostile-input campaign against hatch-bake and hatch-render (docs/security.md).

Runs several hundred generated cases (flag values, hostile files, mutated good files, output
paths) against the binaries of one build tree and checks every run: no crash (signal), no
hang (timeout), no sanitizer report, exit code 0, 1 or 2; for exit 2 nothing on stdout and
exactly one stderr line of printable text; outputs written earlier unchanged unless the run
succeeded. Prints a summary and every violation; exits 1 if there is any.

    python3 tools/hostile/campaign.py build/ci          # release build
    python3 tools/hostile/campaign.py build/asan        # ASan + UBSan build
"""
import os
import random
import shutil
import stat
import subprocess
import sys
import tempfile

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build/dev"
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BAKE = os.path.join(BUILD, "samples/hatch-bake/hatch-bake")
RENDER = os.path.join(BUILD, "samples/hatch-render/hatch-render")
SMALL = ["--finest-size", "32", "--level-count", "2", "--tone-count", "3", "--candidates", "16",
         "--candidates-dark", "16"]
TINY = ["--width", "8", "--height", "8"]
TIMEOUT = 60
rng = random.Random(20261217)

work = tempfile.mkdtemp(prefix="hatch-campaign-")
results = {"cases": 0, "exit0": 0, "exit1": 0, "exit2": 0, "violations": []}


def snapshot(folder):
    files = {}
    for base, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(base, name)
            try:
                with open(path, "rb") as f:
                    files[path] = f.read()
            except OSError:
                files[path] = None
    return files


def run(name, program, args, out_dir=None):
    """One case; `out_dir` holds earlier outputs that must survive a failed run."""
    results["cases"] += 1
    before = snapshot(out_dir) if out_dir else None
    env = dict(os.environ)
    env.setdefault("VK_ICD_FILENAMES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")
    env["ASAN_OPTIONS"] = "detect_leaks=0"
    try:
        p = subprocess.run([program] + args, capture_output=True, timeout=TIMEOUT, env=env,
                           stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        results["violations"].append(f"{name}: hang (> {TIMEOUT} s)")
        return None
    rc = p.returncode
    err = p.stderr
    problems = []
    if rc < 0 or rc > 2:
        problems.append(f"exit code {rc}")
    if b"runtime error:" in err or b"Sanitizer" in err:
        problems.append("sanitizer report")
    if rc == 2:
        lines = err.split(b"\n")
        if lines and lines[-1] == b"":
            lines.pop()
        if len(lines) != 1:
            problems.append(f"{len(lines)} stderr lines")
        if p.stdout:
            problems.append("stdout not empty")
        if any(c < 0x20 or c == 0x7F for c in err.rstrip(b"\n")):
            problems.append("raw control bytes in the message")
        if len(err) > 1200:
            problems.append(f"message of {len(err)} bytes")
    if rc in (0, 1, 2):
        results[f"exit{rc}"] += 1
    if rc == 1:
        # Bad input must never be reported as a runtime failure: the only exit-1 cases here
        # are the deliberate ones (named "fault:").
        if not name.startswith("fault:"):
            problems.append("exit 1 (bad input reported as a runtime failure?)")
    if out_dir and rc != 0 and snapshot(out_dir) != before:
        problems.append("earlier outputs changed or deleted")
    for problem in problems:
        results["violations"].append(f"{name}: {problem}: {err[:300]!r}")
        print(f"violation: {results['violations'][-1]}", flush=True)
    if results["cases"] % 100 == 0:
        print(f"... {results['cases']} cases, {len(results['violations'])} violations", flush=True)
    return rc


HOSTILE_TEXT = [
    "", "-1", "0", "4294967296", "18446744073709551616", "1e309", "-1e309", "nan", "inf",
    "0x10", "1,2", " 5", "5 ", "\x1b[31m", "\x00", "\xff\xfe", "a" * 5000, "3e38,3e38,3e38",
    "1e-45", "-0", "9" * 400,
]


def bytes_arg(text):
    # argv cannot hold NUL: drop it (the file cases carry NUL bytes).
    return text.replace("\x00", "")


def flag_cases():
    spec_keys = ["tone-count", "finest-size", "level-count", "box-level", "stroke-width",
                 "length-min", "length-max", "jitter", "style", "layer-angles",
                 "column-layers", "candidates", "candidates-dark", "tone-curve", "gamma",
                 "tone-targets", "tone-tolerance", "seed", "tone-measure", "base-angle"]
    for key in spec_keys:
        for value in HOSTILE_TEXT:
            run(f"bake --{key} {value[:20]!r}", BAKE,
                SMALL + ["--cpu", "--quiet", f"--{key}={bytes_arg(value)}",
                         "--out", os.path.join(work, "flag-out")])
    for key in ["width", "height", "frames", "fps", "orbit", "camera-distance", "light",
                "ambient", "tiling", "lod-bias", "out", "mesh", "tam", "scene", "model"]:
        for value in HOSTILE_TEXT[:14]:
            args = SMALL + TINY + [f"--{key}={bytes_arg(value)}"]
            if key != "out":
                args += ["--out", os.path.join(work, "flag-render.png")]
            run(f"render --{key} {value[:20]!r}", RENDER, args)


def special_files():
    fifo = os.path.join(work, "fifo")
    os.mkfifo(fifo)
    folder = os.path.join(work, "folder")
    os.makedirs(folder, exist_ok=True)
    return [fifo, "/dev/zero", "/dev/null", "/dev/urandom", folder, "/nonexistent", "/proc/self/mem"]


def file_cases():
    good = {
        "ktx2": open(os.path.join(ROOT, "tests/golden/tiny.ktx2"), "rb").read(),
        "json": open(os.path.join(ROOT, "scenes/sample.json"), "rb").read(),
        "png": open(os.path.join(ROOT, "tests/models/rgby.png"), "rb").read(),
        "gltf": open(os.path.join(ROOT, "tests/models/quad.gltf"), "rb").read(),
        "obj": open(os.path.join(ROOT, "tests/models/quad.obj"), "rb").read(),
        "dae": open(os.path.join(ROOT, "tests/models/quad.dae"), "rb").read(),
        "x": open(os.path.join(ROOT, "tests/models/quad.x"), "rb").read(),
        "spec": b"tone-count=3\nfinest-size=32\nlevel-count=2\ncandidates=16\n",
    }
    targets = [
        ("bake --spec", BAKE, lambda f: ["--spec", f, "--cpu", "--quiet", "--out",
                                         os.path.join(work, "fs-out")], ["spec", "ktx2"]),
        ("bake --stroke-image", BAKE, lambda f: SMALL + ["--stroke-image", f, "--cpu", "--quiet",
                                                         "--out", os.path.join(work, "fs-out")],
         ["png"]),
        ("render --tam", RENDER, lambda f: TINY + ["--tam", f, "--out",
                                                   os.path.join(work, "fs.png")], ["ktx2"]),
        ("render --scene", RENDER, lambda f: SMALL + TINY + ["--scene", f, "--out",
                                                             os.path.join(work, "fs.png")],
         ["json"]),
        ("render --model", RENDER, lambda f: SMALL + TINY + ["--model", f, "--out",
                                                             os.path.join(work, "fs.png")],
         ["gltf", "obj", "dae", "x"]),
    ]
    specials = special_files()
    for label, program, make_args, kinds in targets:
        for path in specials:
            run(f"{label} {path}", program, make_args(path))
        for kind in kinds:
            data = good[kind]
            ext = "txt" if kind == "spec" else kind
            for i in range(24):
                mutated = bytearray(data)
                how = i % 4
                if how == 0:
                    mutated = mutated[: rng.randrange(0, max(1, len(mutated)))]
                elif how == 1:
                    for _ in range(rng.randrange(1, 16)):
                        mutated[rng.randrange(len(mutated))] = rng.randrange(256)
                elif how == 2:
                    mutated = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 4096)))
                else:
                    at = rng.randrange(len(mutated))
                    mutated[at:at] = bytes([rng.randrange(256)]) * rng.randrange(1, 2000)
                path = os.path.join(work, f"m{results['cases']}.{ext}")
                with open(path, "wb") as f:
                    f.write(bytes(mutated))
                run(f"{label} mutated {kind} #{i}", program, make_args(path))


def deep_models():
    cases = {
        "deep.gltf": ('{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":['
                      + ",".join('{"children":[%d]}' % (i + 1) for i in range(20000))
                      + ',{}]}').encode(),
        "dag.gltf": ('{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":['
                     + ",".join('{"children":[%d,%d]}' % (i + 1, i + 1) for i in range(40))
                     + ',{}]}').encode(),
        "deep.dae": (b'<?xml version="1.0"?><COLLADA>' + b"<node>" * 20000 + b"</node>" * 20000
                     + b"</COLLADA>"),
        "deep.x": b"xof 0303txt 0032\n" + b"Frame a {\n" * 50000 + b"}\n" * 50000,
        "many.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\n" + b"o x\n" * 200000 + b"f 1 2 3\n",
        "big.ply": b"ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n",
        "count.dae": b'<COLLADA><float_array count="4000000000">1</float_array></COLLADA>',
    }
    for name, data in cases.items():
        path = os.path.join(work, name)
        with open(path, "wb") as f:
            f.write(data)
        run(f"render --model {name}", RENDER, SMALL + TINY + ["--model", path, "--out",
                                                              os.path.join(work, "d.png")])


def output_cases():
    earlier = os.path.join(work, "earlier")
    os.makedirs(earlier, exist_ok=True)
    run("setup bake", BAKE, SMALL + ["--cpu", "--quiet", "--out", earlier])
    run("setup render", RENDER, SMALL + TINY + ["--frames", "3", "--out",
                                                os.path.join(earlier, "f.png")])
    with open(os.path.join(work, "plainfile"), "w") as f:
        f.write("x")
    outs = ["/proc/x", "/sys/x", "/proc/self/x", os.path.join(work, "plainfile", "sub"),
            "/" + "a" * 300, os.path.join(work, "b" * 256), os.path.join(work, "c" * 4000),
            "/dev/null/x"]
    for out in outs:
        run(f"bake --out {out[:40]}", BAKE, SMALL + ["--cpu", "--quiet", "--out", out])
        run(f"render --out {out[:40]}", RENDER, SMALL + TINY + ["--out", out + ".png"])
    for name in ["a" * 256, "tam/x", "..", ".", "\x1b[2J", "n" * 250]:
        run(f"bake --name {name[:20]!r}", BAKE, SMALL + ["--cpu", "--quiet", "--name", name,
                                                         "--out", earlier], earlier)
    # Frames whose names outgrow NAME_MAX, over the earlier run's frames.
    run("render frames NAME_MAX", RENDER, SMALL + TINY + [
        "--frames", "11", "--out", os.path.join(earlier, "f" * 247 + ".png")], earlier)
    # A write fault: a cell name taken by a directory (exit 1 expected, nothing changed).
    cells = os.path.join(earlier, "tam_cells")
    run("setup cells", BAKE, SMALL + ["--cpu", "--quiet", "--cells", "--out", earlier])
    blocked = os.path.join(cells, "tone02_level1_32.png")
    os.remove(blocked)
    os.makedirs(os.path.join(blocked, "child"))
    run("fault: cell slot is a directory", BAKE,
        SMALL + ["--cpu", "--quiet", "--cells", "--seed", "9", "--out", earlier], earlier)


def stdout_cases():
    for program, args in [(BAKE, SMALL + ["--cpu", "--quiet", "--out", os.path.join(work, "so")]),
                          (RENDER, SMALL + TINY + ["--out", os.path.join(work, "so.png")])]:
        results["cases"] += 1
        p = subprocess.run([program] + args, stdout=open("/dev/full", "w"), stderr=subprocess.PIPE,
                           timeout=TIMEOUT)
        if p.returncode != 1 or b"standard output" not in p.stderr:
            results["violations"].append(f"stdout /dev/full: rc {p.returncode} {p.stderr[:200]!r}")
        else:
            results["exit1"] += 1
        results["cases"] += 1
        p = subprocess.run([program] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           timeout=TIMEOUT, pass_fds=(), close_fds=True,
                           preexec_fn=lambda: os.close(1))
        if p.returncode != 2:
            results["violations"].append(f"stdout closed: rc {p.returncode} {p.stderr[:200]!r}")
        else:
            results["exit2"] += 1


try:
    flag_cases()
    file_cases()
    deep_models()
    output_cases()
    stdout_cases()
finally:
    shutil.rmtree(work, ignore_errors=True)

print(f"{results['cases']} cases: exit 0 {results['exit0']}, exit 1 {results['exit1']}, "
      f"exit 2 {results['exit2']}, violations {len(results['violations'])}")
for v in results["violations"]:
    print("  " + v)
sys.exit(1 if results["violations"] else 0)
