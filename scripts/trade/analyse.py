#!/usr/bin/env python3
"""The trade study's analysis (docs/trade-study.md): reads the bakes' measurements
(`breakwave-bake measure`, DATA/bakes/*.json), the runtime knobs (lod_error, DATA/runtime-knobs.json)
and the llvmpipe frame rates (bench-lines.sh, DATA/runtime-fps.json); derives the wave's observables,
compares each bake with the finest one and with theory, and writes
  DATA/curves.toml      what `breakwave-bake plan` reads,
  DATA/plots/*.dat      what scripts/trade/plots.gp draws,
  DOC                   the tables of docs/trade-study.md, between its BEGIN and END markers.
Usage: analyse.py DATA DOC.  Python 3.11 standard library only.

Theory, with the sources:
  * Incident wave height of a piston wavemaker, linear theory (Biesel & Suquet 1951; Dean &
    Dalrymple, Water Wave Mechanics for Engineers and Scientists, 1991, eq. 6.19):
    H / S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh).
  * Linear shoaling by energy flux with the linear dispersion relation w^2 = g k tanh(kh)
    (Dean & Dalrymple sec. 4.10): H(h) = H0 sqrt(Cg(h0) / Cg(h)).
  * Breaker height for the beach slope (Goda, Random Seas and Design of Maritime Structures,
    3rd ed. 2010, eq. 3.26 with A = 0.17): Hb = A L0 {1 - exp[-1.5 pi h / L0 (1 + 15 tan^(4/3) b)]};
    and the breaker depth index Hb / hb = 0.78 (McCowan 1894).
  * Breaker type from the surf-similarity (Iribarren) number xi0 = tan b / sqrt(H0 / L0)
    (Battjes 1974, Proc. 14th ICCE): spilling < 0.5 < plunging < 3.3 < surging.
  * Run-up of breaking waves on a smooth slope (Hunt 1959, ASCE J. Waterways Harbors Div. 85):
    R / H0 = xi0.
  * At a vertical wall (the wharf), full reflection: a standing wave of height 2 Hi at the wall,
    crest Hi + (pi Hi^2 / L) coth(kh) above still water (Sainflou 1928, second order).
"""
import json
import math
import os
import sys
import tomllib

G = 9.81
BEGIN = "<!-- trade tables: written by scripts/trade/analyse.py (scripts/trade-report.sh); do not edit by hand -->"
END = "<!-- end of trade tables -->"


def wavenumber(omega, h):
    """Linear dispersion w^2 = g k tanh(kh), Newton from the deep-water guess."""
    k = max(omega * omega / G, omega / math.sqrt(G * h))
    for _ in range(60):
        f = G * k * math.tanh(k * h) - omega * omega
        df = G * math.tanh(k * h) + G * k * h / math.cosh(k * h) ** 2
        k -= f / df
    return k


def group_velocity(omega, h):
    k = wavenumber(omega, h)
    c = omega / k
    return 0.5 * c * (1 + 2 * k * h / math.sinh(2 * k * h))


def goda_breaker_height(h, period, slope):
    l0 = G * period * period / (2 * math.pi)
    return 0.17 * l0 * (1 - math.exp(-1.5 * math.pi * h / l0 * (1 + 15 * slope ** (4.0 / 3.0))))


class Scene:
    """What the theory needs from a scene file: depth, bed, wavemaker, wall."""

    def __init__(self, path):
        with open(path, "rb") as f:
            s = tomllib.load(f)
        self.name = s["scene"]["name"]
        self.swl = max(b["y"][1] for b in s["fluid"])
        self.width = s["tank"]["width"]
        wm = s["wavemaker"]
        self.period, self.stroke = wm["period"], wm["stroke"]
        self.slope_points = s.get("slope", [{}])[0].get("points", []) if s.get("slope") else []
        self.wall_x = min((o["x"][0] for o in s.get("obstacle", []) if o["y"][1] > self.swl), default=None)
        self.toe = self.slope_points[0][0] if self.slope_points else (self.wall_x or self.width)
        # The slope the breaking wave runs up: the segment that crosses still water.
        self.slope = 0.0
        for (x0, y0), (x1, y1) in zip(self.slope_points, self.slope_points[1:]):
            if y0 <= self.swl <= y1 or self.slope == 0.0:
                self.slope = (y1 - y0) / (x1 - x0)
                if y0 <= self.swl <= y1:
                    break

    def bed(self, x):
        pts = self.slope_points
        if not pts or x <= pts[0][0]:
            return 0.0
        for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
            if x <= x1:
                return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
        return pts[-1][1]

    def depth(self, x):
        return self.swl - self.bed(x)


def finite(v):
    return v is not None and math.isfinite(v)


def observables(d, scene):
    """The wave's observables from one `measure` file (definitions in docs/trade-study.md)."""
    dx = d["stations"]["dx"]
    xs = [(i + 0.5) * dx for i in range(len(d["stations"]["eta_max"]))]
    hx = [(x, a - b) for x, a, b in zip(xs, d["stations"]["eta_max"], d["stations"]["eta_min"]) if finite(a) and finite(b)]
    end = scene.wall_x if scene.wall_x else scene.width
    # Offshore: the flat bed seaward of the slope (a wall scene: all but the last 0.3 m).
    offshore = [h for x, h in hx if 0.5 <= x <= (scene.toe - 0.1 if scene.slope_points else end - 0.3)]
    h0 = sum(offshore) / len(offshore)
    period = scene.period
    frames = d["frames"]
    col = {c: i for i, c in enumerate(d["frame_columns"])}
    # Breaking events: runs of overturning frames (air pocket >= l0) less than T/2 apart.
    events = []
    last = -1e9
    for f in frames:
        if finite(f[col["pocket"]]) and f[col["pocket"]] > 0:
            t = f[col["time"]]
            if t - last > period / 2:
                events.append({"t": t, "x": f[col["overturn_x_lo"]], "pocket": 0.0})
            events[-1]["pocket"] = max(events[-1]["pocket"], f[col["pocket"]])
            last = t
    t0, t1 = frames[0][col["time"]], frames[-1][col["time"]]
    waves = max(1, round((t1 - t0) / period))
    # Stations where the wave shoals and breaks: shoreward of the slope's toe (a wall scene:
    # from 0.5 m), seaward of the shore or the wall.
    slope_hx = [(x, h) for x, h in hx if (scene.toe if scene.slope_points else 0.5) <= x <= end - 0.02]
    x_hmax, h_max = max(slope_hx, key=lambda p: p[1]) if slope_hx else (None, None)
    x_b = sum(e["x"] for e in events) / len(events) if events else None
    # Wave height before breaking: the largest H seaward of the breaking point.
    x_ref = x_b if x_b is not None else x_hmax
    before = [h for x, h in slope_hx if x <= x_ref + 1e-9] if x_ref is not None else []
    h_b = max(before) if before else None
    # Phase of the first overturn in the wave period (circular mean over the events).
    if events:
        sx = sum(math.cos(2 * math.pi * e["t"] / period) for e in events)
        sy = sum(math.sin(2 * math.pi * e["t"] / period) for e in events)
        phase = (math.atan2(sy, sx) / (2 * math.pi)) % 1.0
    else:
        phase = None
    # Breaker type, by the air pocket (plunging), else by the loss of height shoreward of the
    # breaking point (spilling: a broken front loses more than half its height), else surging.
    plunging_waves = sum(1 for e in events if e["pocket"] >= d["l0"])
    inner = [h for x, h in slope_hx if x_ref is not None and x >= x_ref + 0.1]
    if plunging_waves >= waves / 2:
        kind = "plunging"
    elif h_b and inner and min(inner) < 0.5 * h_b:
        kind = "spilling"
    else:
        kind = "surging"
    # Run-up: the shore end's height above still water, per wave period (mean) and overall (max).
    per_wave = {}
    for f in frames:
        if finite(f[col["shore_y"]]):
            w = int((f[col["time"]] - t0) // period)
            per_wave[w] = max(per_wave.get(w, -1e9), f[col["shore_y"]])
    runups = [v - scene.swl for w, v in per_wave.items() if w < waves]
    splash = sum(f[col["splash"]] for f in frames) / len(frames)
    return {
        "H0": h0, "Hb": h_b, "x_Hmax": x_hmax, "Hmax": h_max, "xb": x_b,
        "hb": scene.depth(x_b) if x_b is not None else None,
        "tb_first": events[0]["t"] if events else None, "phase_b": phase, "events": len(events), "waves": waves,
        "plunging_waves": plunging_waves, "type": kind, "pocket": d["largest_pocket"]["gap"],
        "runup_mean": sum(runups) / len(runups) if runups else None, "runup_max": max(runups) if runups else None,
        "seam_max_rel": d["loop"]["seam_error_max"] / d["loop"]["wave_height"],
        "seam_rms_rel": d["loop"]["seam_error_rms"] / d["loop"]["wave_height"],
        "overturn_frac": d["frames_overturning"] / d["frames_recorded"],
        "splash": splash, "stations": hx,
    }


def envelope_error(d, ref):
    """RMS and max over stations of the differences of the crest and trough envelopes [m]."""
    diffs = []
    for key in ("eta_max", "eta_min"):
        for a, b in zip(d["stations"][key], ref["stations"][key]):
            if finite(a) and finite(b):
                diffs.append(abs(a - b))
    if not diffs:
        return 0.0, 0.0
    return math.sqrt(sum(v * v for v in diffs) / len(diffs)), max(diffs)


def theory(scene, obs):
    omega = 2 * math.pi / scene.period
    h0 = scene.depth(0.5)
    k0 = wavenumber(omega, h0)
    l0 = G * scene.period ** 2 / (2 * math.pi)
    hi = scene.stroke * 2 * (math.cosh(2 * k0 * h0) - 1) / (math.sinh(2 * k0 * h0) + 2 * k0 * h0)
    t = {"Hi_biesel": hi, "L0": l0, "L": 2 * math.pi / k0}
    if scene.slope_points:
        cg0 = group_velocity(omega, h0)
        shoal = []
        x_goda = x_mccowan = None
        x = scene.toe
        while scene.depth(x) > 0.005:
            h = scene.depth(x)
            hs = obs["H0"] * math.sqrt(cg0 / group_velocity(omega, h))
            shoal.append((x, hs, goda_breaker_height(h, scene.period, scene.slope), 0.78 * h))
            if x_goda is None and hs >= goda_breaker_height(h, scene.period, scene.slope):
                x_goda = (x, hs, h)
            if x_mccowan is None and hs >= 0.78 * h:
                x_mccowan = (x, hs, h)
            x += 0.01
        xi0 = scene.slope / math.sqrt(obs["H0"] / l0)
        t.update({
            "shoal": shoal, "xi0": xi0,
            "type": "spilling" if xi0 < 0.5 else "plunging" if xi0 < 3.3 else "surging",
            "goda": x_goda, "mccowan": x_mccowan, "runup_hunt": xi0 * obs["H0"],
            "Hb_goda_at_hb": goda_breaker_height(obs["hb"], scene.period, scene.slope) if obs["hb"] else None,
            "Hshoal_at_xb": obs["H0"] * math.sqrt(cg0 / group_velocity(omega, obs["hb"])) if obs["hb"] else None,
        })
    if scene.wall_x:
        t["wall_crest_sainflou"] = hi + math.pi * hi * hi / t["L"] / math.tanh(k0 * h0)
        t["wall_height_linear"] = 2 * hi
    return t


def fmt(v, digits=3, unit=""):
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    return f"{v:.{digits}f}{unit}"


def main(data, doc_path):
    bakes = []
    for name in sorted(os.listdir(os.path.join(data, "bakes"))):
        if name.endswith(".json"):
            with open(os.path.join(data, "bakes", name)) as f:
                bakes.append(json.load(f))
    scenes = {}
    for b in bakes:
        scenes.setdefault(b["scene"], []).append(b)
    plots = os.path.join(data, "plots")
    os.makedirs(plots, exist_ok=True)
    md = [BEGIN, ""]
    curves = ["# Written by scripts/trade/analyse.py (scripts/trade-report.sh) from the measurements in",
              "# data/trade/; read by `breakwave-bake plan`. Lengths in asset metres, times in seconds.", ""]
    for scene_name, runs in sorted(scenes.items()):
        runs.sort(key=lambda b: -b["l0"])
        scene = Scene(runs[0]["scene_file"])
        ref = runs[-1]
        default = next((b for b in runs if b["preset"] == "default" and abs(b["l0"] - 0.02) < 1e-9), runs[0])
        obs = [observables(b, scene) for b in runs]
        oref = obs[-1]
        th = theory(scene, oref)
        label = lambda b: b["preset"] if b["preset"] != "default" or abs(b["l0"] - default["l0"]) < 1e-12 else f"l0 = {b['l0']:g}"
        md += [f"### {scene_name}: cost and observables", "",
               "| bake | l0 m | particles | steps | bake s | x default | ms/step | peak MiB | load (1 min) | H0 m | Hb m | "
               "breaking x m | phase /T | type | largest pocket m | run-up m (mean / max) | seam max / RMS % H | "
               "overturning frames % | splash / frame |",
               "|" + "---|" * 19]
        for b, o in zip(runs, obs):
            md.append(f"| {label(b)} | {b['l0']:g} | {b['particles']} | {b['steps']} | {b['seconds']['total']:.1f} | "
                      f"{b['seconds']['total'] / default['seconds']['total']:.2f} | "
                      f"{1e3 * b['seconds']['simulate'] / b['steps']:.2f} | {b['peak_rss_mib']:.0f} | "
                      f"{b['load_before'].split()[0]}-{b['load_after'].split()[0]} | {fmt(o['H0'])} | {fmt(o['Hb'])} | "
                      f"{fmt(o['xb'], 2)} | {fmt(o['phase_b'], 2)} | {o['type']} ({o['plunging_waves']}/{o['waves']}) | "
                      f"{fmt(o['pocket'])} | {fmt(o['runup_mean'])} / {fmt(o['runup_max'])} | "
                      f"{100 * o['seam_max_rel']:.1f} / {100 * o['seam_rms_rel']:.1f} | {100 * o['overturn_frac']:.1f} | "
                      f"{o['splash']:.2f} |")
        md += ["", f"### {scene_name}: errors against the finest bake ({label(ref)}, l0 = {ref['l0']:g} m)", "",
               "| bake | surface envelope RMS / max mm | H0 | Hb | breaking x mm | phase /T | type | largest pocket mm | "
               "run-up (mean) mm | seam max, points of % H | overturning frames, points | splash / frame |",
               "|" + "---|" * 12]
        curves.append(f"[scene.{scene_name}]")
        curves.append(f"reference = \"{label(ref)}\"")
        for b, o in zip(runs, obs):
            rms, mx = envelope_error(b, ref)
            rel = lambda a, r: None if a is None or r is None else f"{100 * (a - r) / r:+.1f} %"
            dmm = lambda a, r: None if a is None or r is None else f"{1e3 * (a - r):+.0f}"
            md.append(f"| {label(b)} | {1e3 * rms:.1f} / {1e3 * mx:.1f} | {fmt(rel(o['H0'], oref['H0']))} | "
                      f"{fmt(rel(o['Hb'], oref['Hb']))} | {fmt(dmm(o['xb'], oref['xb']))} | "
                      f"{fmt(None if o['phase_b'] is None or oref['phase_b'] is None else ((o['phase_b'] - oref['phase_b'] + 0.5) % 1) - 0.5, 2)} | "
                      f"{'same' if o['type'] == oref['type'] else o['type']} | {fmt(dmm(o['pocket'], oref['pocket']))} | "
                      f"{fmt(dmm(o['runup_mean'], oref['runup_mean']))} | "
                      f"{100 * (o['seam_max_rel'] - oref['seam_max_rel']):+.1f} | "
                      f"{100 * (o['overturn_frac'] - oref['overturn_frac']):+.1f} | {o['splash'] - oref['splash']:+.2f} |")
            curves += ["", f"[[scene.{scene_name}.bake]]", f"preset = \"{b['preset']}\"", f"label = \"{label(b)}\"",
                       f"l0 = {b['l0']:g}", f"particles = {b['particles']}", f"seconds = {b['seconds']['total']:.2f}",
                       f"seconds_over_default = {b['seconds']['total'] / default['seconds']['total']:.3f}",
                       f"load = \"{b['load_before']}\"", f"peak_rss_mib = {b['peak_rss_mib']:.1f}",
                       f"envelope_error_rms = {rms:.5f}", f"envelope_error_max = {mx:.5f}",
                       f"breaker_type = \"{o['type']}\"", f"is_reference = {'true' if b is ref else 'false'}"]
        curves.append("")
        # Theory against the finest bake (and each bake's own figure in the plots).
        md += ["", f"### {scene_name}: against theory", ""]
        md.append(f"Incident wave height of the piston (linear, Biesel): {th['Hi_biesel']:.3f} m; measured mean H over "
                  f"the flat bed (finest bake, incident and reflected): {oref['H0']:.3f} m; deep-water wavelength "
                  f"L0 = {th['L0']:.2f} m, L = {th['L']:.2f} m at the flat bed's depth.")
        md.append("")
        if "xi0" in th:
            md += ["| bake | Hb m (Goda at its hb) | Hb / hb (McCowan 0.78) | Hb / linear shoaling at xb | breaking x m "
                   "(Goda / McCowan predict) | type (Iribarren xi0) | run-up mean m (Hunt R = xi0 H0) |",
                   "|" + "---|" * 7]
            for b, o in zip(runs, obs):
                t = theory(scene, o)
                md.append(f"| {label(b)} | {fmt(o['Hb'])} ({fmt(t['Hb_goda_at_hb'])}) | "
                          f"{fmt(o['Hb'] / o['hb'] if o['Hb'] and o['hb'] else None, 2)} | "
                          f"{fmt(o['Hb'] / t['Hshoal_at_xb'] if o['Hb'] and t['Hshoal_at_xb'] else None, 2)} | "
                          f"{fmt(o['xb'], 2)} ({fmt(t['goda'][0] if t['goda'] else None, 2)} / "
                          f"{fmt(t['mccowan'][0] if t['mccowan'] else None, 2)}) | "
                          f"{o['type']} ({t['type']}, {t['xi0']:.2f}) | {fmt(o['runup_mean'])} ({t['runup_hunt']:.3f}) |")
            with open(os.path.join(plots, f"{scene_name}-theory.dat"), "w") as f:
                f.write("# x  H_linear_shoaling  H_goda(h)  0.78h  bed\n")
                for x, hs, hg, hm in th["shoal"]:
                    f.write(f"{x:.3f} {hs:.5f} {hg:.5f} {hm:.5f} {scene.bed(x):.5f}\n")
        if scene.wall_x:
            md += ["| bake | largest H within 0.15 m of the wall m (linear 2 Hi) | crest at the wall above still water m, run-up (Sainflou) |",
                   "|---|---|---|"]
            for b, o in zip(runs, obs):
                wall = [h for x, h in o["stations"] if scene.wall_x - 0.15 <= x <= scene.wall_x - 0.02]
                md.append(f"| {label(b)} | {max(wall):.3f} ({th['wall_height_linear']:.3f}) | "
                          f"{fmt(o['runup_max'])} ({th['wall_crest_sainflou']:.3f}) |")
        md.append("")
        for b, o in zip(runs, obs):
            with open(os.path.join(plots, f"{scene_name}-H-{label(b).replace(' ', '').replace('=', '')}.dat"), "w") as f:
                f.write(f"# x  H (max - min of the top surface over the recording), {label(b)}\n")
                for x, h in o["stations"]:
                    f.write(f"{x:.3f} {h:.5f}\n")
        with open(os.path.join(plots, f"{scene_name}-convergence.dat"), "w") as f:
            f.write("# l0  bake_s  particles  envelope_rms_mm  envelope_max_mm  Hb_mm  xb_m  pocket_mm  runup_mm  "
                    "overturning_%  splash  peak_mib  seam_max_%\n")
            nan = float("nan")
            for b, o in zip(runs, obs):
                rms, mx = envelope_error(b, ref)
                f.write(f"{b['l0']:g} {b['seconds']['total']:.2f} {b['particles']} {1e3 * rms:.2f} {1e3 * mx:.2f} "
                        f"{1e3 * o['Hb'] if o['Hb'] else nan:.1f} {o['xb'] if o['xb'] is not None else nan:.3f} "
                        f"{1e3 * o['pocket']:.1f} {1e3 * (o['runup_mean'] or 0):.1f} {100 * o['overturn_frac']:.2f} "
                        f"{o['splash']:.3f} {b['peak_rss_mib']:.1f} {100 * o['seam_max_rel']:.2f}\n")
        with open(os.path.join(plots, f"{scene_name}-breaking.dat"), "w") as f:
            f.write("# l0  xb  Hb  (one line per bake with a breaking point, for the profile plot)\n")
            for b, o in zip(runs, obs):
                if o["xb"] is not None and o["Hb"] is not None:
                    f.write(f"{b['l0']:g} {o['xb']:.3f} {o['Hb']:.4f}\n")

    knobs_path = os.path.join(data, "runtime-knobs.json")
    if os.path.exists(knobs_path):
        with open(knobs_path) as f:
            kn = json.load(f)
        cam = kn["camera"]
        md += ["### Runtime knobs on the default beach", "",
               f"`lod_error --asset` on the default beach, 256 lines, {kn['frames']} frames after 240 of warm-up; camera "
               f"at ({', '.join(f'{v:g}' for v in cam['eye'])}) m looking along the crest, vertical field of view "
               f"{cam['fov_y_degrees']:g} deg, {cam['height_px']} px high. Error: distance of each full-quality vertex "
               "to the knob's surface (asset mm), and that distance over the vertex's distance to the eye in pixels "
               "(an upper bound: errors along the view ray cover fewer).", "",
               "| knob | build ms | vertices | sprites | RMS mm | p99 mm | max mm | RMS px | p99 px | max px |",
               "|" + "---|" * 10]
        curves += ["[runtime]", f"asset = \"{kn['asset']}\"", f"line_spacing = {kn['line_spacing_m']:g}",
                   f"camera_eye = [{', '.join(f'{v:g}' for v in cam['eye'])}]",
                   f"fov_y_degrees = {cam['fov_y_degrees']:g}", f"height_px = {cam['height_px']}", ""]
        groups = {}
        for k in kn["knobs"]:
            e = k["error"]
            md.append(f"| {k['name']} | {k['build_ms']:.3f} | {k['vertices']} | {k['sprites']} | " +
                      (" | ".join(f"{e[c]:.2f}" for c in ("rms_mm", "p99_mm", "max_mm", "rms_px", "p99_px", "max_px"))
                       if e else " | | | | | ") + " |")
            groups.setdefault(k["group"], []).append(k)
            curves += [f"[[runtime.knob]]", f"group = \"{k['group']}\"", f"value = {k['value']:g}",
                       f"build_ms = {k['build_ms']:.4f}", f"vertices = {k['vertices']}"]
            if e:
                curves += [f"rms_mm = {e['rms_mm']:.4f}", f"p99_mm = {e['p99_mm']:.4f}", f"max_mm = {e['max_mm']:.4f}"]
            curves.append("")
        full = groups["full"][0]
        for g, ks in groups.items():
            with open(os.path.join(plots, f"knob-{g}.dat"), "w") as f:
                f.write("# value  build_ms  vertices  rms_mm  p99_mm  max_mm  rms_px  p99_px  max_px\n")
                # The reference sits at its group's default: no decimation / thinning / stride 1,
                # one smoothing pass, the spray uncapped (drawn at 2048).
                # (Thinning: full quality is "thinning from infinitely far", listed first.)
                at = {"decimation": 0, "thinning": 1e9, "smoothing": 1, "spray": 2048, "stride": 1, "lines": 256}
                rows = sorted([(k["value"], k) for k in ks] + [(at.get(g, 0), full)] * (g != "full"),
                              key=lambda p: -p[0] if g == "thinning" else p[0])
                for val, k in rows:
                    e = k["error"] or {}
                    f.write(f"{val if val < 1e9 else 0:g} {k['build_ms']:.4f} {k['vertices']} " +
                            " ".join(f"{e.get(c, 0):.4f}" for c in ("rms_mm", "p99_mm", "max_mm", "rms_px", "p99_px",
                                                                   "max_px")) + "\n")
        md.append("")
    fps_path = os.path.join(data, "runtime-fps.json")
    if os.path.exists(fps_path):
        with open(fps_path) as f:
            runs = json.load(f)
        by = {}
        for r in runs:
            by.setdefault((r["lines"], r["config"]), []).append(r)
        md += ["### llvmpipe frame rate against lines (default beach, 1280x720)", "",
               "`breakwave-bench ASSET --frames 100 --warmup 10 --lines N --size 1280x720 [--full-quality]`, two "
               "interleaved rounds (scripts/trade/bench-lines.sh); fps of each round, the load average before it.", "",
               "| lines | full quality fps | triangles | default LOD fps | triangles | load |", "|---|---|---|---|---|---|"]
        with open(os.path.join(plots, "fps-lines.dat"), "w") as f:
            f.write("# lines  fps_full(median of rounds)  fps_lod  cpu_ms_full  cpu_ms_lod\n")
            for n in sorted({k[0] for k in by}):
                a, b = by.get((n, "full-quality"), []), by.get((n, "default-lod"), [])
                med = lambda rs, key: sorted(r["bench"][key] for r in rs)[len(rs) // 2] if rs else float("nan")
                fa = " / ".join(f"{r['bench']['fps']:.1f}" for r in a)
                fb = " / ".join(f"{r['bench']['fps']:.1f}" for r in b)
                md.append(f"| {n} | {fa} | "
                          f"{a[0]['bench']['triangles_per_frame']['median'] if a else '-'} | "
                          f"{fb} | "
                          f"{b[0]['bench']['triangles_per_frame']['median'] if b else '-'} | "
                          f"{', '.join(str(r['load']) for r in a + b)} |")
                f.write(f"{n} {med(a, 'fps'):.2f} {med(b, 'fps'):.2f} {med(a, 'cpu_ms_per_frame'):.2f} "
                        f"{med(b, 'cpu_ms_per_frame'):.2f}\n")
                curves += ["[[runtime.fps]]", f"lines = {n}", f"full_quality = {med(a, 'fps'):.2f}",
                           f"default_lod = {med(b, 'fps'):.2f}", ""]
        md.append("")
    md.append(END)
    with open(doc_path) as f:
        doc = f.read()
    if BEGIN not in doc or END not in doc:
        sys.exit(f"analyse.py: {doc_path} has no '{BEGIN}' ... '{END}' block to rewrite")
    doc = doc[:doc.index(BEGIN)] + "\n".join(md) + doc[doc.index(END) + len(END):]
    with open(doc_path + ".tmp", "w") as f:
        f.write(doc)
    os.replace(doc_path + ".tmp", doc_path)
    with open(os.path.join(data, "curves.toml"), "w") as f:
        f.write("\n".join(curves) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: analyse.py DATA DOC.md")
    main(sys.argv[1], sys.argv[2])
