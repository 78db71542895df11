#!/usr/bin/python3
"""The seed study's three figures and its claims table, from the tables pdamp wrote.

    /usr/bin/python3 examples/seed_study/plot_seed_study.py results/seed_study [--no-figures]

Reads OUT/{validation,fill,density}/{frf,cases,baseline}.csv and writes
  OUT/figures/validation_frf.{png,svg}   tip FRF at 0.4 N, 50 % fill, with and without particles
  OUT/figures/fill_frf.{png,svg}         tip FRFs at 1.6 N for each fill ratio
  OUT/figures/density_peak.{png,svg}     peak tip response and peak reduction against density
  OUT/claims.md                          which of the seed's claims hold, from these numbers
Columns are found by name, not position, and a trailing "_1" (dimensionless unit) is ignored,
so tables written with either spelling are read alike; a column that is missing is an error
naming the file and the names tried.
"""
import csv
import math
import os
import re
import sys


def norm(name):
    """Column name without the "_1" of a dimensionless unit: fill_ratio_1 -> fill_ratio."""
    return re.sub(r"_1(?=_|$)", "", name.strip())


class Table:
    def __init__(self, path):
        self.path = path
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            self.rows = [r for r in reader if r]
        self.names = [norm(h) for h in header]

    def find(self, *candidates, prefix=False, required=True):
        for c in candidates:
            c = norm(c)
            for i, n in enumerate(self.names):
                if n == c or (prefix and n.startswith(c)):
                    return i
        if required:
            sys.exit(f"{self.path}: no column {' or '.join(candidates)} (columns: {', '.join(self.names)})")
        return None

    def column(self, *candidates, prefix=False, required=True, convert=float):
        i = self.find(*candidates, prefix=prefix, required=required)
        if i is None:
            return None
        return [convert(r[i]) for r in self.rows]


def number(s):
    try:
        return float(s)
    except ValueError:
        return math.nan


class Study:
    """One run folder: per case its parameter value, its FRF points and its summary."""

    def __init__(self, folder, parameter):
        self.folder = folder
        frf = Table(os.path.join(folder, "frf.csv"))
        cases = Table(os.path.join(folder, "cases.csv"))
        base = Table(os.path.join(folder, "baseline.csv"))
        self.baseline_f = base.column("frequency_Hz")
        self.baseline_h = base.column("frf_displacement_per_unit_load", "frf_displacement_m_per_N", prefix=True)
        self.force = frf.column("excitation_amplitude_N", prefix=True)[0]
        # FRF points, per case, sorted by frequency (refined points included wherever they are).
        case = frf.column("case", convert=int)
        f = frf.column("frequency_Hz")
        x = frf.column("displacement_amplitude_m")
        settled = frf.column("settled", convert=lambda s: s.strip() not in ("0", "false", "no"))
        spread = frf.column("displacement_spread_m", "displacement_amplitude_m_sd", "displacement_amplitude_m_se",
                            required=False, convert=number)
        response = frf.column("response", convert=str)
        first = response[0]
        self.points = {}
        for i in range(len(case)):
            if response[i] != first:
                continue
            s = spread[i] if spread is not None else math.nan
            self.points.setdefault(case[i], []).append((f[i], x[i], settled[i], s))
        for k in self.points:
            self.points[k].sort()
        # Per case.
        self.cases = cases.column("case", convert=int)
        self.value = dict(zip(self.cases, cases.column(parameter, prefix=True)))
        col = lambda *n: dict(zip(self.cases, cases.column(*n, prefix=True)))
        self.particles = col("particles")
        self.resonance = col("resonance_frequency_Hz")
        self.peak = col("peak_displacement_m")
        self.exact_empty_peak = col("exact_empty_peak_displacement_m")
        # The reduction against the empty structure's exact (linear-model) peak.
        self.reduction = col("peak_reduction_vs_exact_empty_dB", "peak_reduction_exact_dB", "peak_reduction_dB")
        # Its 95 % interval (point standard errors and the curve's resolution, docs/theory/coupling.md),
        # and the resonance's; absent in tables without intervals: the peak sample's spread instead.
        low = cases.column("peak_reduction_vs_exact_empty_low_dB", required=False, convert=number)
        high = cases.column("peak_reduction_vs_exact_empty_high_dB", required=False, convert=number)
        self.reduction_interval = dict(zip(self.cases, zip(low, high))) if low and high else None
        low = cases.column("resonance_frequency_low_Hz", required=False, convert=number)
        high = cases.column("resonance_frequency_high_Hz", required=False, convert=number)
        self.resonance_interval = dict(zip(self.cases, zip(low, high))) if low and high else None
        self.all_settled = dict(zip(self.cases, cases.column("all_settled", convert=lambda s: s.strip() == "1")))

    def empty_resonance(self):
        empty = [k for k in self.cases if self.particles[k] == 0]
        if empty:  # the linear model's exact resonance
            return self.resonance[empty[0]]
        i = max(range(len(self.baseline_h)), key=lambda j: self.baseline_h[j])
        return self.baseline_f[i]


def plot_frfs(plt, ax, study, label_of):
    ax.semilogy(study.baseline_f, [h * study.force * 1e3 for h in study.baseline_h], color="0.6", lw=1.0,
                label="empty blade (linear model)")
    for k in sorted(study.points):
        pts = study.points[k]
        if study.particles.get(k, 0) == 0:
            continue  # the empty case is the linear curve above
        f = [p[0] for p in pts]
        x = [p[1] * 1e3 for p in pts]
        err = [0.0 if math.isnan(p[3]) else p[3] * 1e3 for p in pts]
        line = ax.errorbar(f, x, yerr=err, fmt="-", lw=1.2, capsize=2, label=label_of(k))
        colour = line[0].get_color()
        done = [(p[0], p[1] * 1e3) for p in pts if p[2]]
        un = [(p[0], p[1] * 1e3) for p in pts if not p[2]]
        if done:
            ax.plot([u[0] for u in done], [u[1] for u in done], "o", color=colour, ms=4, zorder=3)
        if un:
            ax.plot([u[0] for u in un], [u[1] for u in un], "o", mfc="white", mec=colour, ms=5, zorder=3)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("tip displacement amplitude (mm)")
    ax.grid(True, which="both", alpha=0.3)


def save(fig, out, name):
    os.makedirs(os.path.join(out, "figures"), exist_ok=True)
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, "figures", f"{name}.{ext}"), dpi=150, bbox_inches="tight")


def figures(out, val, fill, dens):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    note = "open markers: not settled within sweep.max_cycles; bars: block-to-block spread"
    fig, ax = plt.subplots(figsize=(7, 4.5))
    plot_frfs(plt, ax, val, lambda k: f"with particles: {val.value[k] * 100:.0f} % fill, {val.particles[k]:.0f} balls")
    ax.set_title(f"Validation: blade tip FRF at {val.force:g} N, with and without particles\n{note}", fontsize=9)
    ax.legend(fontsize=8)
    save(fig, out, "validation_frf")
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    plot_frfs(plt, ax, fill, lambda k: f"{fill.value[k] * 100:.0f} % fill ({fill.particles[k]:.0f} balls)")
    ax.set_title(f"Fill study: blade tip FRFs at {fill.force:g} N, 2 mm steel balls\n{note}", fontsize=9)
    ax.legend(fontsize=8)
    save(fig, out, "fill_frf")
    plt.close(fig)

    ks = sorted(k for k in dens.cases if dens.particles[k] > 0)
    rho = [dens.value[k] for k in ks]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    a1.plot(rho, [dens.peak[k] * 1e3 for k in ks], "o-", label="with particles (50 % fill)")
    a1.axhline(dens.exact_empty_peak[ks[0]] * 1e3, color="0.6", ls="--", label="empty blade (linear model, exact peak)")
    for k in ks:
        if not dens.all_settled[k]:
            a1.plot(dens.value[k], dens.peak[k] * 1e3, "o", mfc="white", mec="C0", ms=8)
    a1.set_ylabel("peak tip displacement (mm)")
    a1.set_ylim(bottom=0)
    a1.legend(fontsize=8)
    a1.grid(True, which="both", alpha=0.3)
    a1.set_title(f"Density study at {dens.force:g} N, 50 % fill, 2 mm balls\n"
                 "open markers: some point of the case not settled", fontsize=9)
    a2.plot(rho, [dens.reduction[k] for k in ks], "s-", color="C3")
    a2.set_ylabel("peak reduction (dB)")
    a2.set_xlabel("ball density (kg/m³)")
    a2.set_xscale("log")
    a2.grid(True, which="both", alpha=0.3)
    save(fig, out, "density_peak")
    plt.close(fig)


def peak_scatter(s, k):
    """The block-to-block spread of the sample nearest case k's peak, in dB of its amplitude."""
    if s.particles[k] == 0 or k not in s.points:
        return 0.0
    p = min(s.points[k], key=lambda q: abs(q[0] - s.resonance[k]))
    if p[1] > 0 and not math.isnan(p[3]):
        return 20 * math.log10(1 + p[3] / p[1])
    return 0.0


class Figure:
    """A figure with its interval [low, high]: the 95 % interval of the tables where they give one,
    else the value ± the peak sample's block-to-block spread."""

    def __init__(self, value, low, high):
        self.value, self.low, self.high = value, low, high

    def __str__(self):
        return f"{self.value:.1f} [{self.low:.1f}, {self.high:.1f}]"

    def apart(self, other):
        """The two intervals do not overlap: the difference is resolved."""
        return self.high < other.low or other.high < self.low


def reduction_of(s, k):
    r = s.reduction[k]
    if s.reduction_interval is not None and not any(map(math.isnan, s.reduction_interval[k])):
        return Figure(r, *s.reduction_interval[k])
    n = peak_scatter(s, k)
    return Figure(r, r - n, r + n)


def claims(val, fill, dens):
    """The seed's claims, each judged from this example's numbers by the stated criterion. A
    difference counts as resolved when the two cases' intervals do not overlap."""
    lines = []
    fk = sorted((k for k in fill.cases if fill.particles[k] > 0), key=lambda k: fill.value[k])
    dk = sorted((k for k in dens.cases if dens.particles[k] > 0), key=lambda k: dens.value[k])
    red_f = {round(fill.value[k] * 100): reduction_of(fill, k) for k in fk}
    red_d = [(dens.value[k], reduction_of(dens, k)) for k in dk]
    vk = [k for k in val.cases if val.particles[k] > 0][0]
    f50 = [k for k in fk if round(fill.value[k] * 100) == 50][0]
    force_effect = abs(fill.reduction[f50] - val.reduction[vk])
    span_f = max(r.value for r in red_f.values()) - min(r.value for r in red_f.values())
    span_d = max(r.value for _, r in red_d) - min(r.value for _, r in red_d)
    ok = span_f > force_effect and span_d > force_effect
    lines.append(("Fill ratio and density dominate",
                  "holds" if ok else ("partly: fill ratio does, density does not" if span_f > force_effect
                                      else "does not hold"),
                  f"peak reduction spans {span_f:.1f} dB over fill 30-90 % and {span_d:.1f} dB over density "
                  f"400-18 000 kg/m³, against {force_effect:.1f} dB for a 4x force (0.4 -> 1.6 N at 50 % fill, "
                  f"{reduction_of(val, vk)} -> {red_f[50]} dB); criterion: each span larger than the force's "
                  "effect (size, friction and restitution are not varied here)"))
    steps = list(zip(red_d, red_d[1:]))
    mono = all(b[1].value < a[1].value for a, b in steps)
    unresolved = [f"{a[0]:g} -> {b[0]:g}" for a, b in steps if not a[1].apart(b[1])]
    ends = red_d[0][1].apart(red_d[-1][1])
    if mono:
        verdict = ("holds" if not unresolved else "holds as a trend (the lightest and the densest apart, "
                   "the steps between within their intervals)" if ends
                   else "not resolved: the means fall with density, within the intervals")
    else:
        verdict = "partly: the densest damp better than the lightest, not at every step" if ends else \
            "does not hold on the means (every difference within the intervals)" if unresolved == \
            [f"{a[0]:g} -> {b[0]:g}" for a, b in steps] else "does not hold"
    lines.append(("Denser particles damp better", verdict,
                  "peak reduction (dB) by density (kg/m³): " + ", ".join(f"{d:g}: {r}" for d, r in red_d)
                  + "; criterion: the reduction grows with every step in density"
                  + (f" (steps within the intervals: {', '.join(unresolved)})" if unresolved else "")))
    r30, r50, r70 = red_f[30], red_f[50], red_f[70]
    better = r70.value < r30.value and r70.value < r50.value
    resolved = r70.apart(r30) and r70.apart(r50)
    lines.append(("70 % fill damps better than 30 % and 50 %",
                  ("holds" if resolved else "not resolved: 70 % is best on the means, within the intervals")
                  if better else "does not hold",
                  f"peak reduction at 30 / 50 / 70 % fill: {r30} / {r50} / {r70} dB (1.6 N)"))
    f0 = fill.empty_resonance()
    ri = fill.resonance_interval

    def shift(k):
        x = fill.resonance[k] - f0
        if ri is None or any(map(math.isnan, ri[k])):
            return x, f"{x:+.2f} Hz"
        return x, f"{x:+.2f} Hz [{ri[k][0] - f0:+.2f}, {ri[k][1] - f0:+.2f}]"

    shifts = [(round(fill.value[k] * 100), *shift(k)) for k in fk]
    worst = max(abs(x) for _, x, _ in shifts)
    reach = max((max(abs(ri[k][0] - f0), abs(ri[k][1] - f0)) for k in fk if not any(map(math.isnan, ri[k]))),
                default=0.0) if ri is not None else 0.0
    limit = 0.01 * f0
    beyond = ri is not None and any(min(abs(ri[k][0] - f0), abs(ri[k][1] - f0)) >= limit
                                    and (ri[k][0] - f0) * (ri[k][1] - f0) > 0 for k in fk)
    verdict = ("does not hold" if beyond else "holds" if worst < limit and reach < limit else
               f"holds on the means; the intervals reach {reach:.1f} Hz ({100 * reach / f0:.1f} %)"
               if worst < limit else
               f"not resolved: a mean shift of {worst:.2f} Hz, with intervals reaching {reach:.1f} Hz")
    lines.append(("Fill ratio hardly moves the resonance", verdict,
                  f"resonance shift from the empty blade's {f0:.2f} Hz by fill (%): "
                  + ", ".join(f"{p}: {t}" for p, _, t in shifts)
                  + f"; criterion: every shift below 1 % ({0.01 * f0:.2f} Hz)"))
    unsettled = [f"{os.path.basename(s.folder)} case {k}" for s in (val, fill, dens) for k in s.cases
                 if not s.all_settled[k]]
    text = "| claim | in pdamp | from these numbers |\n|---|---|---|\n"
    text += "".join(f"| {a} | {b} | {c} |\n" for a, b, c in lines)
    text += ("\n[low, high] is each figure's 95 % interval (`cases.csv`: the points' standard errors and the "
             "refined curve's resolution; docs/theory/coupling.md); a difference counts as resolved when the two "
             "intervals do not overlap.\n")
    text += ("\nCases with a point not settled within sweep.max_cycles: " +
             (", ".join(unsettled) if unsettled else "none") + "\n")
    return text


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if len(args) != 1:
        sys.exit(__doc__)
    out = args[0]
    val = Study(os.path.join(out, "validation"), "fill_ratio")
    fill = Study(os.path.join(out, "fill"), "fill_ratio")
    dens = Study(os.path.join(out, "density"), "density")
    if "--no-figures" not in sys.argv:
        figures(out, val, fill, dens)
    text = claims(val, fill, dens)
    with open(os.path.join(out, "claims.md"), "w") as f:
        f.write(text)
    print(text, end="")
    for s in (val, fill, dens):
        print(f"{s.folder}: " + "; ".join(
            f"case {k}: {s.value[k]:g}, {s.particles[k]:.0f} balls, resonance {s.resonance[k]:.2f} Hz, peak "
            f"{s.peak[k] * 1e3:.3f} mm, {s.reduction[k]:+.2f} dB{'' if s.all_settled[k] else ' *'}"
            for k in s.cases))


if __name__ == "__main__":
    main()
