#!/usr/bin/env python3
"""pdamp against LIGGGHTS on the vibrated-bed benchmark case (see bench/README.md).

For each case (N spheres, Young's modulus E):
  1. `vibrated_bed_case N E dir` writes the settled bed, the box mesh and the case parameters;
  2. LIGGGHTS steps that bed for the same number of steps as the pdamp benchmark, on one core
     (one MPI rank), and its own "Loop time" (wall clock of the run section) is read back;
  3. the pdamp benchmark of the same case (bench_vibrated_bed) is run;
  4. the table of particle-steps per second of both and their ratio is printed (Markdown).
Both programs run one after the other, single-threaded, on the same machine, alternately
--repeat times; the best run of each is kept (on a shared machine the slow runs are the ones that
lost the core to other work). Both are bound to the same processor (taskset; --cpu). Compare the
ratios, not the absolute figures, between machines.

Usage: bench/liggghts/compare.py [--build build/bench] [--cases 500:2e8,4000:2e11,...] [--repeat 3] [--work DIR]
                                 [--cpu last|none|K]
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

# Same count as bench_vibrated_bed.cpp: about 2e7 particle-steps per case.
PARTICLE_STEPS = 2.0e7
DEFAULT_CASES = "500:2e8,500:2e11,4000:2e8,4000:2e11,32000:2e8,32000:2e11"

LIGGGHTS_INPUT = """\
# Vibrated bed of {n} steel spheres, E = {youngs:g} Pa (written by bench/liggghts/compare.py).
atom_style      granular
atom_modify     map array
boundary        f f f
newton          off
communicate     single vel yes
units           si
hard_particles  yes
processors      1 1 1

read_data       bed.data

# Neighbour list: same skin as pdamp, rebuilt when a sphere has moved more than skin/2.
neighbor        {skin:.17g} bin
neigh_modify    delay 0 every 1 check yes

# One material for spheres and walls; Hertz normal force clipped at zero (limitForce, as pdamp),
# incremental tangential spring with history and Coulomb friction.
fix m1 all property/global youngsModulus peratomtype {youngs:.17g}
fix m2 all property/global poissonsRatio peratomtype {poisson}
fix m3 all property/global coefficientRestitution peratomtypepair 1 {restitution_liggghts:.17g}
fix m4 all property/global coefficientFriction peratomtypepair 1 {friction}
pair_style      gran model hertz tangential history limitForce on
pair_coeff      * *

timestep        {dt:.17g}
fix gravi all gravity {gravity} vector 0.0 0.0 -1.0

# The box cavity as one closed mesh, moving as a whole: u(t) = A sin(2 pi t / T) along z.
fix cad all mesh/surface file box.stl type 1
fix walls all wall/gran model hertz tangential history mesh n_meshes 1 meshes cad limitForce on
fix shake all move/mesh mesh cad wiggle amplitude 0.0 0.0 {amplitude:.17g} period {period:.17g}

fix integr all nve/sphere

# Particle-particle contacts (each pair counted by both partners), sampled about 20 times.
compute cpa all contact/atom
compute nc all reduce sum c_cpa
thermo_style    custom step atoms ke c_nc
thermo          {thermo_every}
thermo_modify   norm no

run             {steps}
"""


def read_case(path):
    case = {}
    with open(path) as f:
        for line in f:
            key, _, value = line.partition("=")
            case[key.strip()] = value.strip()
    return case


def pinned(command, cpu):
    """The command bound to one processor (taskset), so that the scheduler cannot move it between
    cores mid-run: on a shared machine such moves cost either program up to a third of its speed."""
    return (["taskset", "-c", str(cpu)] + command) if cpu is not None else command


def run_liggghts(folder, case, steps, cpu):
    with open(os.path.join(folder, "in.vibrated_bed"), "w") as f:
        f.write(LIGGGHTS_INPUT.format(
            n=int(case["n"]), youngs=float(case["youngs"]), skin=float(case["skin"]),
            poisson=case["poisson"], restitution_liggghts=float(case["restitution_liggghts"]),
            friction=case["friction"], dt=float(case["dt"]), gravity=case["gravity"],
            amplitude=float(case["amplitude"]), period=1.0 / float(case["frequency"]),
            thermo_every=max(1, steps // 20), steps=steps))
    env = dict(os.environ, OMP_NUM_THREADS="1")
    t0 = time.time()
    proc = subprocess.Popen(pinned(["liggghts", "-in", "in.vibrated_bed", "-log", "log.liggghts", "-nocite"], cpu),
                            cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    out = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.time() - t0
    if status != 0 or "Loop time" not in out:
        sys.exit(f"LIGGGHTS failed in {folder}:\n{out[-3000:]}")
    m = re.search(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps with (\d+) atoms", out)
    loop, nsteps, natoms = float(m.group(1)), int(m.group(2)), int(m.group(3))
    # Thermo rows after the header "Step Atoms KinEng nc" (skip step 0: the start, no contacts yet).
    rows = re.findall(r"^\s+(\d+)\s+(\d+)\s+(\S+)\s+(\S+)\s*$", out, re.M)
    contacts = [float(r[3]) / natoms for r in rows if int(r[0]) > 0]
    return {
        "loop_time": loop, "steps": nsteps, "atoms": natoms,
        "rate": natoms * nsteps / loop,
        "pp_contacts": sum(contacts) / len(contacts) if contacts else float("nan"),
        "process_cpu": usage.ru_utime + usage.ru_stime, "process_wall": wall,
    }


def run_pdamp(build, n, youngs, cpu):
    exe = os.path.join(build, "bench", "bench_vibrated_bed")
    flt = f"^BM_VibratedBed/N:{n}/E:{int(round(youngs))}/"
    out = subprocess.run(pinned([exe, f"--benchmark_filter={flt}", "--benchmark_format=json"], cpu),
                         check=True, capture_output=True, text=True).stdout
    b = json.loads(out)["benchmarks"][0]
    return {"rate": b["particle_steps/s"], "pp_contacts": b["pp_contacts/particle"],
            "contacts": b["contacts/particle"], "steps": b["iterations"],
            "cpu_over_real": b["cpu_time"] / b["real_time"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build/bench", help="the bench preset's build folder")
    ap.add_argument("--cases", default=DEFAULT_CASES, help="N:E pairs, comma-separated")
    ap.add_argument("--repeat", type=int, default=3, help="alternate runs of each program; the best is kept")
    ap.add_argument("--work", default=None, help="folder for the LIGGGHTS runs (default: a temporary one)")
    ap.add_argument("--cpu", default="last",
                    help="processor both programs are bound to: a number, 'last' (default) or 'none'")
    args = ap.parse_args()
    if args.cpu == "none" or shutil.which("taskset") is None:
        cpu = None
    else:
        cpu = max(os.sched_getaffinity(0)) if args.cpu == "last" else int(args.cpu)
    work = args.work or tempfile.mkdtemp(prefix="pdamp_vs_liggghts_")
    writer = os.path.join(args.build, "bench", "vibrated_bed_case")
    rows = []
    for item in args.cases.split(","):
        n_text, e_text = item.split(":")
        n, youngs = int(n_text), float(e_text)
        steps = int(PARTICLE_STEPS / n)  # as steps_for() in bench_vibrated_bed.cpp
        folder = os.path.join(work, f"N{n}_E{e_text}")
        os.makedirs(folder, exist_ok=True)
        subprocess.run([writer, str(n), repr(youngs), folder], check=True)
        case = read_case(os.path.join(folder, "case.txt"))
        lg = pd = None
        for _ in range(args.repeat):
            run = run_liggghts(folder, case, steps, cpu)
            lg = run if lg is None or run["rate"] > lg["rate"] else lg
            run = run_pdamp(args.build, n, youngs, cpu)
            pd = run if pd is None or run["rate"] > pd["rate"] else pd
        if pd["steps"] != steps:
            sys.exit(f"step counts differ: pdamp {pd['steps']}, LIGGGHTS {steps}")
        rows.append((n, e_text, float(case["dt"]), steps, pd, lg))
        print(f"N = {n}, E = {e_text}: pdamp {pd['rate']:.3e}, LIGGGHTS {lg['rate']:.3e} particle-steps/s, "
              f"ratio {pd['rate'] / lg['rate']:.2f}", file=sys.stderr, flush=True)

    print("| N | E (Pa) | dt (s) | steps | pdamp (particle-steps/s) | LIGGGHTS (particle-steps/s) | ratio "
          "| pp contacts/particle pdamp / LIGGGHTS | all contacts/particle pdamp |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n, e_text, dt, steps, pd, lg in rows:
        print(f"| {n} | {float(e_text):.0e} | {dt:.3g} | {steps} | {pd['rate']:.3g} | {lg['rate']:.3g} "
              f"| {pd['rate'] / lg['rate']:.2f} | {pd['pp_contacts']:.2f} / {lg['pp_contacts']:.2f} "
              f"| {pd['contacts']:.2f} |")
    print(f"\nLIGGGHTS runs in {work}", file=sys.stderr)


if __name__ == "__main__":
    main()
