#!/usr/bin/python3
"""The per-fault table of a fault campaign (docs/faults.md): one row per fault kind.

    /usr/bin/python3 tools/fault-campaign-table.py out/faults [more runs...]

Reads each run's results.jsonl (`boomerang trials` with a `fault` variable) and prints a
Markdown table: trials, detected (and how: the nav's health, a failsafe), the median and
maximum detection delay, success within the scenario's radius (summary.json's), the home
error's median, and the outcomes and endings.

A fault is judged from when it took effect (`effective_at_s`: it first changed what the
nav got; a gyro's scale error waits for a turn, a GPS fault after the jam never acts),
and the rig credits the nav's first new sign after that to every fault acting
(docs/faults.md). A sign long after is seldom the fault's (a harmless fault is
"detected" by the GPS-less return's first fix gap minutes later), so the table counts a
fault detected when the sign came within --window seconds of its effect (30 by default)
and lists the later ones apart; "latent" counts the faults that never acted, "harmless"
those that acted, were not detected in the window, and whose trial still landed home.
Uses only the standard library.
"""
import json
import statistics
import sys
from collections import Counter, defaultdict
from pathlib import Path


def load(run):
    lines = []
    for text in (Path(run) / "results.jsonl").read_text().splitlines():
        if text.strip():
            lines.append(json.loads(text))
    return lines


def median(values):
    return statistics.median(values) if values else None


def fmt(v, digits=1):
    return "–" if v is None else f"{v:.{digits}f}"


def main(runs, window):
    rows = defaultdict(list)
    for run in runs:
        for line in load(run):
            kind = line.get("params", {}).get("fault")
            if kind is None:
                continue
            rows[kind].append(line)
    total = Counter()
    print(f"| fault | trials | latent | detected ≤ {window:g} s | later sign | harmless | missed | "
          "detection delay median / max, s | detected by | home ≤ 5 m | home error median, m | outcomes | endings |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for kind in sorted(rows):
        lines = rows[kind]
        n = len(lines)
        detected, delays, harmless, started, late, latent = 0, [], 0, 0, 0, 0
        signs = Counter()
        outcomes, endings = Counter(), Counter()
        errors = []
        success = 0
        for l in lines:
            faults = l.get("faults", [])
            f = faults[0] if faults else {}
            outcomes[l.get("outcome", "?")] += 1
            endings[l.get("ending", "?")] += 1
            errors.append(l.get("home_error_m", float("nan")))
            success += 1 if l.get("success") else 0
            if not f.get("started", False):
                continue
            started += 1
            if not f.get("effective", True):
                latent += 1
                continue
            if f.get("detected") and f["detection_delay_s"] <= window:
                detected += 1
                delays.append(f["detection_delay_s"])
                sign = f.get("detected_by", "?")
                signs[sign.split(": ", 1)[-1] if sign.startswith("nav health: ") else sign] += 1
                continue
            late += 1 if f.get("detected") else 0
            if l.get("success"):
                harmless += 1
        total["trials"] += n
        total["started"] += started
        total["detected"] += detected
        total["harmless"] += harmless
        total["success"] += success
        for k, v in endings.items():
            total["ending." + k] += v
        for k, v in outcomes.items():
            total["outcome." + k] += v
        not_started = n - started
        trials = f"{n}" + (f" ({not_started} ended before it)" if not_started else "")
        total["late"] += late
        total["latent"] += latent
        missed = started - latent - detected - harmless
        total["missed"] += missed
        print(f"| {kind} | {trials} | {latent} | {detected}/{started - latent} | {late} | {harmless} | {missed} | {fmt(median(delays))} / "
              f"{fmt(max(delays) if delays else None)} | {', '.join(f'{k} {v}' for k, v in signs.most_common(2)) or '–'} | {success}/{n} | {fmt(median(errors), 2)} | "
              f"{', '.join(f'{k} {v}' for k, v in sorted(outcomes.items()))} | "
              f"{', '.join(f'{k} {v}' for k, v in sorted(endings.items()))} |")
    print()
    print(f"All: {total['trials']} trials, {total['started']} faults started, {total['detected']} detected within "
          f"{window:g} s of acting, {total['latent']} never acted, {total['late']} with only a later sign, {total['harmless']} not detected but home (harmless), {total['missed']} missed (not detected, not home), {total['success']} home within the radius; endings: "
          + ", ".join(f"{k[7:]} {v}" for k, v in sorted(total.items()) if k.startswith("ending."))
          + "; outcomes: " + ", ".join(f"{k[8:]} {v}" for k, v in sorted(total.items()) if k.startswith("outcome.")))


if __name__ == "__main__":
    args = sys.argv[1:]
    window = 30.0
    if len(args) >= 2 and args[0] == "--window":
        window = float(args[1])
        args = args[2:]
    if not args:
        sys.exit(__doc__)
    main(args, window)
