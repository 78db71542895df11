#include "pdamp/io/frf_plots.hpp"

#include "pdamp/io/plot.hpp"

namespace pdamp::io {

namespace {
// The script reads only the tables (so it can be edited and re-run on a finished study) and
// knows their columns by the names of io/units.hpp.
const char* kFrfPlot = R"PY(# Plots of a pdamp frequency-response study, from the tables in this folder (frf.csv, cases.csv,
# runs.csv, energy.csv, baseline.csv); every figure as PNG and SVG. Edit and re-run:
#   python3 plot_frf.py [FOLDER]
#   frf_<parameter>[_<k>]   FRF family: amplitude (log) and phase against frequency, one curve per
#                           case (mean over the seeds), the empty structure's linear FRF over the band
#   reduction_<parameter>   peak reduction, peak amplitude and resonance frequency against it
#   energy_split            the particles' dissipated power by mechanism at resonance, per case
# Error bars: the columns name_low_UNIT / name_high_UNIT when the tables have them; otherwise the
# standard error over the seeds (sd / sqrt(count)), or a point's block-to-block spread.
import csv, math, os, sys
from collections import defaultdict
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.ticker
from matplotlib.lines import Line2D

folder = sys.argv[1] if len(sys.argv) > 1 else "."
def read(name):
    path = os.path.join(folder, name)
    return list(csv.DictReader(open(path))) if os.path.exists(path) else []
frf, cases, runs, energy, base = read("frf.csv"), read("cases.csv"), read("runs.csv"), read("energy.csv"), read("baseline.csv")
if not frf or not cases:
    sys.exit("plot_frf.py: no frf.csv / cases.csv in " + folder)
plt.rcParams.update({"font.size": 9, "axes.titlesize": 10, "legend.fontsize": 8, "svg.hashsalt": "pdamp", "svg.fonttype": "none"})

UNITS = ("m_per_s2_per_N", "kg_per_m3", "N_s_per_m", "m_per_s2", "m_per_s", "m_per_N", "rad_per_s", "N_per_m",
         "per_s", "kg_m2", "percent", "Hz", "dB", "rad", "kg", "Pa", "s2", "N", "W", "J", "m", "s")
def split_unit(col):
    for u in UNITS:
        if col.endswith("_" + u):
            return col[: -len(u) - 1], u
    return col, ""
def marked(col, marker):  # resonance_frequency_Hz -> resonance_frequency_low_Hz
    stem, u = split_unit(col)
    return f"{stem}_{marker}" + (f"_{u}" if u else "")
def num(row, col, default=math.nan):
    v = row.get(col, "")
    try:
        return float(v)
    except ValueError:
        return default

# The varied parameters: the columns between `case` and the first figure of cases.csv.
header = list(cases[0].keys())
params = header[1 : header.index("seeds")] if "seeds" in header else []
force = any(c.startswith("excitation_amplitude_N") for c in frf[0])
load_unit = "N" if force else "m/s²"
frf_col = "frf_displacement_m_per_N" if force else "frf_displacement_s2"
frf_unit = "m/N" if force else "s²"
first_response = frf[0]["response"]
seed_count = max(int(num(c, "seeds", 1)) for c in cases)

NAMES = {"fill_ratio": "fill ratio", "count": "particle count", "density": "particle density",
         "diameter": "particle diameter", "youngs_modulus": "Young's modulus", "friction": "friction coefficient",
         "restitution": "restitution", "cavity_scale": "cavity scale", "amplitude": "excitation amplitude"}
# Values in the units a designer reads: (scale, unit text, axis label unit).
SHOW = {"fill_ratio": (100.0, " %", "%"), "density": (1.0, " kg/m³", "kg/m³"), "diameter": (1e3, " mm", "mm"),
        "youngs_modulus": (1e-9, " GPa", "GPa"), "count": (1.0, "", ""), "friction": (1.0, "", ""),
        "restitution": (1.0, "", ""), "cavity_scale": (1.0, "×", ""), "amplitude": (1.0, " " + load_unit, load_unit)}
def pname(col):
    return split_unit(col)[0]
def pretty(col, value):
    p = pname(col)
    scale, unit, _ = SHOW.get(p, (1.0, "", ""))
    v = float(value) * scale
    text = f"{v:.4g}"
    if "e" in text and 1.0 <= abs(v) < 1e9:
        text = f"{v:.0f}"  # 18000, not 1.8e+04
    text += unit
    if p == "friction": return f"μ = {text}"
    if p == "restitution": return f"e = {text}"
    if p == "count": return f"{text} particles"
    if p == "cavity_scale": return f"cavity {text}"
    return text
def axis_label(col):
    p = pname(col)
    unit = SHOW.get(p, (1.0, "", ""))[2]
    return NAMES.get(p, p) + (f" [{unit}]" if unit else "")
def axis_value(col, value):
    return float(value) * SHOW.get(pname(col), (1.0, "", ""))[0]
def describe(row, cols):
    return ", ".join(pretty(q, row[q]) for q in cols)
def describe_named(row, cols):  # "particle diameter 2 mm, μ = 0.3"
    return ", ".join(pretty(q, row[q]) if pname(q) in ("friction", "restitution", "count", "cavity_scale")
                     else f"{NAMES.get(pname(q), pname(q))} {pretty(q, row[q])}" for q in cols)

def save(fig, name):
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(folder, f"{name}.{ext}"), dpi=130)
    plt.close(fig)

def excitation_text(values):
    amps = sorted({float(v) for v in values})
    return "excitation " + ", ".join(f"{a:.3g}" for a in amps) + " " + load_unit

def bars(row, col, fallback_sd=None, count=1):
    """(lower, upper) error bar lengths of a figure: its interval columns, else sd / sqrt(count)."""
    v = num(row, col)
    lo, hi = num(row, marked(col, "low")), num(row, marked(col, "high"))
    if math.isfinite(lo) and math.isfinite(hi):
        return max(v - lo, 0.0), max(hi - v, 0.0)
    if lo == -math.inf and math.isfinite(hi):  # unbounded below (a peak reduction of a chaotic peak)
        return math.inf, max(hi - v, 0.0)
    sd = num(row, marked(col, "sd")) if fallback_sd is None else fallback_sd
    if math.isfinite(sd) and count > 1:
        return sd / math.sqrt(count), sd / math.sqrt(count)
    return 0.0, 0.0

# ---- FRF families ------------------------------------------------------------------------------
# Per case and frequency: the mean over the seeds of |X| / load and phase, with an error bar (the
# point's interval columns, else the standard error over the seeds, else one seed's block spread),
# and whether every seed's point settled.
points = defaultdict(lambda: defaultdict(list))
for r in frf:
    if r["response"] == first_response:
        points[r["case"]][num(r, "frequency_Hz")].append(r)
def phase_curve(radians):
    # Unwrapped along the frequencies (each step the nearest of the 2 pi multiples, so a curve
    # through resonance stays continuous), then shifted by whole turns to start in (-270, 90] deg.
    out = []
    for r in radians:
        d = math.degrees(r)
        out.append(d if not out else d - 360.0 * round((d - out[-1]) / 360.0))
    shift = 360.0 * math.floor((out[0] + 270.0) / 360.0) if out else 0.0
    return [d - shift for d in out]
def case_curve(cid):
    out = []
    for f, rs in sorted(points[cid].items()):
        load = [abs(num(r, [c for c in r if c.startswith("excitation_amplitude")][0])) for r in rs]
        a = [num(r, frf_col) for r in rs]
        ph = [num(r, "displacement_phase_rad") for r in rs]
        ph = [p - 2 * math.pi * round((p - ph[0]) / (2 * math.pi)) for p in ph]
        mean = sum(a) / len(a)
        lo, hi = [num(r, "displacement_amplitude_low_m") / l for r, l in zip(rs, load)], \
                 [num(r, "displacement_amplitude_high_m") / l for r, l in zip(rs, load)]
        if all(math.isfinite(x) for x in lo + hi):
            err = (mean - sum(lo) / len(lo), sum(hi) / len(hi) - mean)
        elif len(a) > 1:
            sd = math.sqrt(sum((x - mean) ** 2 for x in a) / (len(a) - 1))
            err = (sd / math.sqrt(len(a)),) * 2
        else:
            s = num(rs[0], "displacement_spread_m", 0.0) / load[0]
            err = (s, s) if math.isfinite(s) else (0.0, 0.0)
        settled = all(r["settled"] == "1" for r in rs)
        out.append((f, mean, err, sum(ph) / len(ph), settled))
    return out

case_rows = {c["case"]: c for c in cases}
def empty_case(c):
    return num(c, "particles", 1.0) == 0.0
families = params if params else [None]
for p in families:
    others = [q for q in params if q != p]
    groups = defaultdict(list)
    for c in cases:
        groups[tuple(c[q] for q in others)].append(c)
    keys = sorted(groups, key=lambda k: [float(v) for v in k])[:6]  # at most six figures per parameter
    for k, key in enumerate(keys):
        cs = sorted(groups[key], key=lambda c: float(c[p]) if p else 0.0)
        fig, (ax, axp) = plt.subplots(2, 1, figsize=(7.5, 6.5), sharex=True, gridspec_kw={"height_ratios": [2.2, 1]})
        if base:
            ax.plot([num(b, "frequency_Hz") for b in base], [num(b, frf_col) for b in base], "-", color="0.25",
                    lw=1.2, zorder=1, marker="s" if len(base) < 3 else None, label="empty structure (linear)")
        cmap = plt.get_cmap("viridis")
        for i, c in enumerate(cs):
            curve = case_curve(c["case"])
            if not curve:
                continue
            colour = "0.55" if empty_case(c) else cmap(0.8 * i / max(len(cs) - 1, 1))
            text = (pretty(p, c[p]) if p else "damped") + (" (empty damper)" if empty_case(c) and pname(p) != "count" else "")
            text = "empty damper" if empty_case(c) and pname(p) == "count" else text
            f = [x[0] for x in curve]
            y = [x[1] for x in curve]
            err = [[x[2][0] for x in curve], [x[2][1] for x in curve]]
            ax.errorbar(f, y, yerr=err, fmt="-", color=colour, lw=1.3, capsize=2, elinewidth=0.8, label=text, zorder=2)
            phase = phase_curve([x[3] for x in curve])
            for x, ph in zip(curve, phase):
                ax.plot(x[0], x[1], "o", ms=4, color=colour, mfc=colour if x[4] else "white", zorder=3)
                axp.plot(x[0], ph, "o", ms=3.5, color=colour, mfc=colour if x[4] else "white")
            axp.plot(f, phase, "-", color=colour, lw=1)
        ax.set_yscale("log")
        ax.set_ylabel(f"|x| / load at {first_response} [{frf_unit}]")
        ax.grid(True, which="both", alpha=0.3)
        handles, labels = ax.get_legend_handles_labels()
        handles.append(Line2D([], [], ls="", marker="o", color="0.3", mfc="white"))
        labels.append("not settled")
        ax.legend(handles, labels, title=NAMES.get(pname(p), pname(p)) if p else None, ncol=2 if len(cs) > 6 else 1)
        amps = [c[q] for c in cs for q in params if pname(q) == "amplitude"] or \
               [num(r, [c for c in r if c.startswith("excitation_amplitude")][0]) for r in frf[:1]]
        fixed = describe_named(cs[0], [q for q in others if pname(q) != "amplitude"])
        title = "Frequency response" + (f": {NAMES.get(pname(p), pname(p))}" if p else "")
        sub = ("" if p and pname(p) == "amplitude" else excitation_text(amps)) + (f"; {fixed}" if fixed else "")
        sub += f"; mean of {seed_count} seeds" if seed_count > 1 else ""
        ax.set_title(title + ("\n" + sub.strip("; ") if sub.strip("; ") else ""))
        axp.set_ylabel("phase of x to load [°]")
        axp.yaxis.set_major_locator(matplotlib.ticker.MultipleLocator(90))
        axp.set_xlabel("frequency [Hz]")
        axp.grid(True, alpha=0.3)
        save(fig, (f"frf_{pname(p)}" if p else "frf") + (f"_{k + 1}" if len(keys) > 1 else ""))

# ---- Peak reduction, peak amplitude and resonance against each parameter -------------------------
reduction = "peak_reduction_vs_exact_empty_dB" if "peak_reduction_vs_exact_empty_dB" in header else "peak_reduction_dB"
for p in params:
    others = [q for q in params if q != p]
    groups = defaultdict(list)
    for c in cases:
        groups[tuple(c[q] for q in others)].append(c)
    fig, axes = plt.subplots(3, 1, figsize=(6.5, 8), sharex=True)
    for key in sorted(groups, key=lambda k: [float(v) for v in k])[:8]:
        cs = sorted(groups[key], key=lambda c: float(c[p]))
        x = [axis_value(p, c[p]) for c in cs]
        label = describe(cs[0], others) or None
        for ax, col, scale in ((axes[0], reduction, 1.0), (axes[1], "peak_displacement_m", 1e3),
                               (axes[2], "resonance_frequency_Hz", 1.0)):
            y = [num(c, col) * scale for c in cs]
            e = [bars(c, col, count=int(num(c, "seeds", 1))) for c in cs]
            finite = [(a if math.isfinite(a) else 0.0, b) for a, b in e]
            line = ax.errorbar(x, y, yerr=[[a * scale for a, _ in finite], [b * scale for _, b in finite]],
                               fmt="o-", ms=4, capsize=3, label=label)
            for xi, yi, (a, _) in zip(x, y, e):  # an interval without a low end: an arrow down
                if not math.isfinite(a):
                    ax.annotate("", xy=(xi, yi - 4.0), xytext=(xi, yi),
                                arrowprops=dict(arrowstyle="->", color=line[0].get_color(), lw=1))
            if col == "peak_displacement_m":
                ref = [num(c, "exact_empty_peak_displacement_m") * 1e3 for c in cs]
                ax.plot(x, ref, "--", color=line[0].get_color(), lw=1, alpha=0.7)
    xs = [axis_value(p, c[p]) for c in cases]
    if min(xs) > 0 and max(xs) / min(xs) > 20:
        axes[2].set_xscale("log")
    axes[0].axhline(0.0, color="0.5", lw=0.8)
    axes[0].set_ylabel("peak reduction [dB]")
    axes[1].set_ylabel(f"peak |x| at {first_response} [mm]")
    axes[1].plot([], [], "--", color="0.3", lw=1, label="empty structure (linear)")
    axes[2].set_ylabel("resonance [Hz]")
    axes[2].set_xlabel(axis_label(p))
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.ticklabel_format(axis="y", useOffset=False)
    axes[1].legend()
    amps = [c[q] for c in cases for q in params if pname(q) == "amplitude"] or \
           [num(r, [c for c in r if c.startswith("excitation_amplitude")][0]) for r in frf[:1]]
    if marked(reduction, "low") in header:
        how = "error bars: the intervals of the tables"
    elif seed_count > 1:
        how = f"error bars: standard error over {seed_count} seeds"
    else:
        how = "one seed, no interval in the tables"
    axes[0].set_title(f"Peak reduction against {NAMES.get(pname(p), pname(p))}\n"
                      + ("" if pname(p) == "amplitude" else excitation_text(amps) + "; ") + how)
    save(fig, f"reduction_{pname(p)}")

# ---- Energy split at resonance ------------------------------------------------------------------
# Per run the energy row at its resonance sample (the frequency nearest runs.csv's resonance),
# then the mean over the seeds of each case.
MECH = [("normal_damping_W", "normal damping"), ("tangential_damping_W", "tangential damping"),
        ("friction_slip_W", "friction slip"), ("rolling_W", "rolling resistance")]
run_res = {(r["case"], r.get("fill_seed", "")): num(r, "resonance_frequency_Hz") for r in runs}
by_run = defaultdict(list)
for e in energy:
    by_run[(e["case"], e.get("fill_seed", ""))].append(e)
at_res = defaultdict(list)
for key, rows in by_run.items():
    f0 = run_res.get(key, math.nan)
    if rows and math.isfinite(f0):
        at_res[key[0]].append(min(rows, key=lambda e: abs(num(e, "frequency_Hz") - f0)))
shown = [c for c in cases if at_res.get(c["case"]) and not empty_case(c)]
if shown and energy and all(m in energy[0] for m, _ in MECH):
    mean = lambda rows, col: sum(num(e, col, 0.0) for e in rows) / len(rows)
    x = list(range(len(shown)))
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(max(8, 0.9 * len(shown) + 4), 4.5),
                                  gridspec_kw={"width_ratios": [2, 1]})
    bottom = [0.0] * len(shown)
    scale, unit = (1e3, "mW")
    for (col, name), colour in zip(MECH, ("#4c72b0", "#55a868", "#c44e52", "#8172b2")):
        v = [mean(at_res[c["case"]], col) * scale for c in shown]
        ax.bar(x, v, bottom=bottom, color=colour, label=name, width=0.7)
        bottom = [b + y for b, y in zip(bottom, v)]
    # Above each bar: the particles' share of the power put in (the rest goes to structural damping).
    for xi, c, top in zip(x, shown, bottom):
        pin = mean(at_res[c["case"]], "input_power_W") * scale
        if pin > 0:
            ax.annotate(f"{100 * top / pin:.3g} % of input", (xi, top), ha="center", va="bottom", fontsize=7,
                        xytext=(0, 2), textcoords="offset points")
    ax.set_ylim(0, 1.15 * max(bottom + [1e-12]))
    labels = [describe(c, params).replace(", ", "\n") or f"case {c['case']}" for c in shown]
    ax.set_xticks(x)
    ax.set_xticklabels(labels, rotation=0 if len(shown) <= 6 else 45, ha="center" if len(shown) <= 6 else "right")
    ax.set_ylabel(f"particles' dissipated power at resonance [{unit}]")
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(loc="upper left")
    amps = [c[q] for c in cases for q in params if pname(q) == "amplitude"] or \
           [num(r, [c for c in r if c.startswith("excitation_amplitude")][0]) for r in frf[:1]]
    ax.set_title("Dissipated power by mechanism at resonance\n" + excitation_text(amps)
                 + (f"; mean of {seed_count} seeds" if seed_count > 1 else ""))
    # Where it is dissipated: between particles or at the walls (share of the particles' total).
    pp = [mean(at_res[c["case"]], "particle_particle_W") for c in shown]
    pw = [mean(at_res[c["case"]], "particle_wall_W") for c in shown]
    tot = [a + b if a + b > 0 else 1.0 for a, b in zip(pp, pw)]
    ax2.bar(x, [100 * a / t for a, t in zip(pp, tot)], color="#dd8452", label="particle–particle", width=0.7)
    ax2.bar(x, [100 * b / t for b, t in zip(pw, tot)], bottom=[100 * a / t for a, t in zip(pp, tot)],
            color="#937860", label="particle–wall", width=0.7)
    ax2.set_xticks(x)
    ax2.set_xticklabels(labels, rotation=0 if len(shown) <= 2 else 45, ha="center" if len(shown) <= 2 else "right")
    ax2.set_ylim(0, 100)
    ax2.set_ylabel("share of particle dissipation [%]")
    ax2.set_title("Between particles or at the walls")
    ax2.legend(loc="lower right")
    save(fig, "energy_split")
)PY";
}  // namespace

bool plot_frf(const std::string& folder, const std::vector<std::string>&, bool quiet) {
  return run_plot_script(folder, "plot_frf.py", kFrfPlot, quiet);
}

}  // namespace pdamp::io
