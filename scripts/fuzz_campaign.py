#!/usr/bin/env python3
"""Mutation campaign through the command-line program: mutated case files run with `pdamp check`.

Each mutant is one of the case files given (default: examples/*.toml and tests/smoke/bad/*.toml)
with 1 to 4 mutations: a number replaced by an extreme one (0, -1, 1e308, 5e-324, nan, 2^63, ...),
a line deleted, duplicated or swapped with a line of another file, a dictionary token inserted
(fuzz/dict/toml.dict: TOML syntax and every schema key), a byte flipped, inserted or deleted, a
long or control-character string inserted. Every mutant is run as `pdamp check MUTANT` with a time
limit and must end in one of two ways:
  - exit 0 (a valid case), or
  - exit 2 with exactly one line on stderr, "pdamp: error: ...", of at most 300 bytes, with no
    control characters;
anything else is a finding: an internal error (exit 3), a crash (a signal), a hang (the time
limit), more than one line, a longer line. Findings are copied to OUT/findings/ with a note of
what happened; a summary (counts, the slowest mutant, the longest error line) is printed and
written to OUT/summary.json. The mutation stream is fixed by --seed: a rerun is the same campaign.

Usage: scripts/fuzz_campaign.py [--pdamp build/release/pdamp] [--count 5000] [--seed 1]
                                [--timeout 10] [--jobs 2] [--out build/fuzz_campaign] [FILES...]
"""
import argparse
import concurrent.futures as cf
import glob
import json
import os
import random
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NUMBERS = ["0", "-1", "1", "2", "1e308", "-1e308", "5e-324", "1e-10", "1e-300", "nan", "inf", "-inf",
           "9223372036854775807", "-9223372036854775808", "9007199254740993", "1e200", "1e300", "0.0",
           "1e9", "100000", "5e7", "1e6", "4294967296", "0.5", "0.74", "1e-6"]
STRINGS = ["\"" + "x" * 5000 + "\"", "\"a\\nb\\u001b[2J\"", "\"\\u0000\"", "\"\"", "'lit'", "\"box\"",
           "\"cylinder\"", "[]", "[[]]", "{}", "[1e200, 0, 1e200]", "[0, 0, 0]", "[1e300, 0, 0]",
           "[" + ", ".join(["0.1"] * 3000) + "]"]


def load_dict(path):
    tokens = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line.startswith('"') or len(line) < 2:
                continue
            body = line[1:-1]
            body = re.sub(r"\\x([0-9a-fA-F]{2})", lambda m: chr(int(m.group(1), 16)), body)
            tokens.append(body.replace('\\"', '"').replace("\\\\", "\\"))
    return tokens


def mutate(text, others, tokens, rng):
    for _ in range(rng.randint(1, 4)):
        op = rng.randrange(8)
        lines = text.split("\n")
        if op == 0:  # an extreme number for a number
            spans = [m.span() for m in re.finditer(r"-?\d+(\.\d+)?([eE][-+]?\d+)?", text)]
            if spans:
                a, b = rng.choice(spans)
                text = text[:a] + rng.choice(NUMBERS) + text[b:]
        elif op == 1 and len(lines) > 1:  # delete a line
            del lines[rng.randrange(len(lines))]
            text = "\n".join(lines)
        elif op == 2:  # duplicate a line
            i = rng.randrange(len(lines))
            lines.insert(rng.randrange(len(lines) + 1), lines[i])
            text = "\n".join(lines)
        elif op == 3:  # a line of another file
            o = rng.choice(others).split("\n")
            lines.insert(rng.randrange(len(lines) + 1), rng.choice(o))
            text = "\n".join(lines)
        elif op == 4 and tokens:  # a dictionary token
            i = rng.randrange(len(text) + 1)
            text = text[:i] + rng.choice(tokens) + text[i:]
        elif op == 5:  # a value replaced by an odd string or list
            spans = [m.span(1) for m in re.finditer(r"=\s*([^,}\n]+)", text)]
            if spans:
                a, b = rng.choice(spans)
                text = text[:a] + rng.choice(STRINGS + NUMBERS) + text[b:]
        elif op == 6 and text:  # a byte flipped, inserted or deleted
            i = rng.randrange(len(text))
            kind = rng.randrange(3)
            if kind == 0:
                text = text[:i] + chr(ord(text[i]) ^ (1 << rng.randrange(7))) + text[i + 1:]
            elif kind == 1:
                text = text[:i] + chr(rng.randrange(1, 128)) + text[i:]
            else:
                text = text[:i] + text[i + 1:]
        else:  # the same key twice with another value
            keys = re.findall(r"^(\w+)\s*=", text, flags=re.M)
            if keys:
                lines.insert(rng.randrange(len(lines) + 1), f"{rng.choice(keys)} = {rng.choice(NUMBERS)}")
                text = "\n".join(lines)
    return text


def run_one(args):
    pdamp, path, timeout = args
    t0 = time.monotonic()
    try:
        p = subprocess.run([pdamp, "check", path], capture_output=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return path, "hang", None, timeout, b""
    dt = time.monotonic() - t0
    return path, p.returncode, p.stderr, dt, p.stdout


def verdict(rc, err):
    """None when the outcome is acceptable, else what is wrong."""
    if rc == "hang":
        return "hang (time limit)"
    if rc < 0:
        return f"crash (signal {-rc})"
    if rc == 0:
        return None
    if rc == 3 or b"internal error" in err:
        return "internal error"
    if rc != 2:
        return f"exit {rc}"
    lines = err.decode("utf-8", "replace").rstrip("\n").split("\n")
    if len(lines) != 1:
        return f"{len(lines)} lines on stderr"
    line = lines[0]
    if not line.startswith("pdamp: error: "):
        return "not an error line"
    if len(line.encode("utf-8")) > 300:
        return f"error line of {len(line.encode('utf-8'))} bytes"
    if any(ord(ch) < 0x20 or ord(ch) == 0x7f for ch in line):
        return "control character in the error line"
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--pdamp", default=os.path.join(ROOT, "build/release/pdamp"))
    ap.add_argument("--count", type=int, default=5000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=10.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "build/fuzz_campaign"))
    ap.add_argument("files", nargs="*")
    a = ap.parse_args()
    files = a.files or sorted(glob.glob(os.path.join(ROOT, "examples/*.toml")) +
                              glob.glob(os.path.join(ROOT, "tests/smoke/bad/*.toml")))
    seeds = [open(f, encoding="utf-8").read() for f in files]
    tokens = load_dict(os.path.join(ROOT, "fuzz/dict/toml.dict"))
    rng = random.Random(a.seed)
    mdir, fdir = os.path.join(a.out, "mutants"), os.path.join(a.out, "findings")
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(mdir)
    os.makedirs(fdir)
    jobs = []
    for k in range(a.count):
        text = mutate(rng.choice(seeds), seeds, tokens, rng)
        path = os.path.join(mdir, f"m{k:05d}.toml")
        with open(path, "w", encoding="utf-8", errors="surrogateescape") as f:
            f.write(text)
        jobs.append((a.pdamp, path, a.timeout))
    counts = {"valid": 0, "input error": 0}
    findings, slowest, longest = [], (0.0, ""), (0, "")
    t0 = time.monotonic()
    # Run from the mutants' folder: a mutated run.output is never written by check anyway.
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        for path, rc, err, dt, _ in ex.map(run_one, jobs):
            what = verdict(rc, err)
            name = os.path.basename(path)
            if dt > slowest[0]:
                slowest = (dt, name)
            if what is None:
                counts["valid" if rc == 0 else "input error"] += 1
                if rc == 2:
                    n = len(err.rstrip(b"\n"))
                    if n > longest[0]:
                        longest = (n, name)
                os.remove(path)
            else:
                counts[what] = counts.get(what, 0) + 1
                shutil.copy(path, fdir)
                with open(os.path.join(fdir, name + ".txt"), "wb") as f:
                    f.write(f"{what}\n".encode() + (err or b""))
                findings.append({"mutant": name, "what": what})
    summary = {"mutants": a.count, "seed": a.seed, "timeout_s": a.timeout, "wall_s": round(time.monotonic() - t0, 1),
               "outcomes": counts, "findings": findings, "slowest_s": round(slowest[0], 2),
               "slowest_mutant": slowest[1], "longest_error_line_bytes": longest[0]}
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    print(json.dumps({k: v for k, v in summary.items() if k != "findings"}))
    for fi in findings[:20]:
        print(f"finding: {fi['mutant']}: {fi['what']}")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
