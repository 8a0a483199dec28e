"""The measuring half of tools/speed-vs-baseline (read that script's header): runs each workload with the
baseline and the new CLI alternately, CPU from the child's rusage (os.wait4: user + system), simulated time
from the summary's end_time_s, medians over the repetitions, a Markdown table of ratios new/base.

usage: speed_vs_baseline.py BASE_BIN NEW_BIN REPS SAMPLES EST_REPS [PEER_DIR PEER_PYTHON]
"""
import csv
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def one_run_copy(src, dst, speed=None, phases=None):
    """The shipped file without its sweep and perturbation blocks (one nominal run) and without `subject:`
    lines (the human subject, the only one c69f579 knows); `speed` replaces the vehicle's speed; `phases`
    adds `integrator.phases: <phases>` (a key c69f579 does not know: for the new binary only)."""
    out, skip, block = [], False, None
    for ln in strip_subject(open(os.path.join(ROOT, src)), phases):
        if re.match(r"^[A-Za-z_]", ln):
            block = ln.split(":")[0]
            skip = block in ("sweep", "perturb")
        if skip:
            continue
        if speed and block == "vehicle" and re.match(r"^  speed:", ln):
            ln = f"  speed: {speed}\n"
        out.append(ln)
    with open(dst, "w") as f:
        f.writelines(out)


def strip_subject(lines, phases=None):
    """The lines without `subject:` (the human subject on both binaries), with `phases: <phases>` after
    `integrator:` when asked."""
    for ln in lines:
        if re.match(r"^\s+subject:", ln):
            continue
        yield ln
        if phases and re.match(r"^integrator:", ln):
            yield f"  phases: {phases}\n"


def like_case(src, dst, phases=None):
    """The estimate case without `subject:` lines (the human subject on both binaries)."""
    with open(dst, "w") as f:
        f.writelines(strip_subject(open(os.path.join(ROOT, src)), phases))


def timed(cmd, cpus=None):
    """(user+system CPU s, wall s) of a child; raises on a non-zero exit."""
    if cpus is not None:
        cmd = ["taskset", "-c", cpus] + cmd
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    err = p.stderr.read()
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} exited {p.returncode}: {err.decode(errors='replace')[-2000:]}")
    return ru.ru_utime + ru.ru_stime, wall


def summary(out_dir):
    rows = list(csv.DictReader(open(os.path.join(out_dir, "summary.csv"))))
    f = lambda r, k: float(r[k]) if r.get(k) not in (None, "") else float("nan")
    return dict(
        sim_s=sum(f(r, "end_time_s") for r in rows),
        throw=[f(r, "throw_distance_m") for r in rows],
        pen_g=max(f(r, "max_penetration_ground_m") for r in rows) if "max_penetration_ground_m" in rows[0] else float("nan"),
        excess=max(f(r, "max_joint_limit_excess_rad") for r in rows) if "max_joint_limit_excess_rad" in rows[0] else float("nan"),
        runs=len(rows),
    )


def run_workload(binary, files, tmp, cpus=None):
    out = tempfile.mkdtemp(dir=tmp)
    cpu, wall = timed([binary, "run", *files, "-o", out, "-j", "1", "--no-logs", "-q"], cpus)
    s = summary(out)
    shutil.rmtree(out)
    s["cpu_s"], s["wall_s"] = cpu, wall
    return s


def run_estimate(binary, case, samples, tmp):
    out = tempfile.mkdtemp(dir=tmp)
    cpu, wall = timed([binary, "estimate", case, "-o", out, "-j", "1", "--samples", str(samples)])
    md = open(os.path.join(out, "estimate.md")).read()
    shutil.rmtree(out)
    return dict(cpu_s=cpu, wall_s=wall, md=md)


def med(xs):
    return statistics.median(xs)


def callgrind_ir(binary, files, tmp):
    """Instructions of one run of the workload under callgrind (independent of the machine's load)."""
    out = tempfile.mkdtemp(dir=tmp)
    cg = os.path.join(out, "cg.out")
    r = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={cg}", binary, "run", *files,
                        "-o", os.path.join(out, "o"), "-j", "1", "--no-logs", "-q"], capture_output=True, text=True)
    m = re.search(r"Collected : (\d+)", r.stderr)
    shutil.rmtree(out)
    return int(m.group(1)) if m else float("nan")


# The variants: c69f579, this checkout as shipped (integrator.phases: adaptive, the default since
# 2026-12-22), this checkout with `phases: fixed` (vehicle workloads only; the same files otherwise).
VARIANTS = ("base", "new", "fixed")

# pedimpact's cheapest solver setting within the MuJoCo peer's bar (≤ 5 mm penetration, ≤ 2° joint-limit
# excess) on the E7 landings, among those `examples/equal_accuracy.rs` sweeps, whose better-converged
# neighbours (2 PGS; 1 ms with 4 substeps) pass too: measured 2026-12-22, docs/performance.md. Only the peer
# comparison uses it.
EQ_SETTING = {"dt": "2 ms", "substeps": "8", "pgs_iterations": "1"}


def main():
    base, new, reps, samples, est_reps = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
    peer_dir = sys.argv[6] if len(sys.argv) > 7 else None
    peer_py = sys.argv[7] if len(sys.argv) > 7 else None
    bins = dict(base=base, new=new, fixed=new)
    cg = os.environ.get("SPEED_CALLGRIND", "0") == "1"
    tmp = tempfile.mkdtemp(prefix="speed-vs-baseline-")
    try:
        wl = []  # (name, {variant: files})
        for mph in (30, 40):
            for n in range(1, 5):
                fs = {}
                for v in VARIANTS:
                    f = os.path.join(tmp, f"e9-s{n}-{mph}mph-{v}.yaml")
                    one_run_copy(f"scenarios/paper/e9-scenario-{n}.yaml", f, f"{mph} mph", "fixed" if v == "fixed" else None)
                    fs[v] = [f]
                wl.append((f"E9 s{n} {mph} mph", fs))
        fs = {}
        for v in VARIANTS:
            f = os.path.join(tmp, f"side-on-{v}.yaml")
            one_run_copy("scenarios/validation/side-on-sedan-40kmh.yaml", f, None, "fixed" if v == "fixed" else None)
            fs[v] = [f]
        wl.append(("side-on sedan 40 km/h", fs))
        f = os.path.join(tmp, "e7.yaml")
        with open(f, "w") as g:
            g.writelines(strip_subject(open(os.path.join(ROOT, "scenarios/paper/e3-e7-launch-angle-dummy.yaml"))))
        wl.append(("E7 dummy landings (17 launches, no vehicle)", {"base": [f], "new": [f]}))

        if os.environ.get("SPEED_ONLY_PEER", "0") == "1":
            wl_run = []
        else:
            wl_run = wl
        print(f"{reps} repetitions per variant, alternating (the order rotates), medians; one thread, no logs; "
              "CPU = the child's user + system time (getrusage) / simulated time (end_time_s)")
        cols = "| workload | simulated s base / new / fixed | CPU s per simulated s: base | new (as shipped: adaptive) | new, phases: fixed | **new/base** | **fixed/base** |"
        if cg:
            cols += " instructions per simulated s, base, G | **new/base** | **fixed/base** |"
        print(cols + " throw base / new / fixed, m |")
        print("|---" * (cols.count("|")) + "|")
        tot = {v: [0.0, 0.0] for v in VARIANTS}  # E9: CPU, simulated
        tot_ir = {v: 0.0 for v in VARIANTS}
        for name, fs in wl_run:
            vs = [v for v in VARIANTS if v in fs]
            per, last = {v: [] for v in vs}, {}
            for rep in range(reps):
                order = vs[rep % len(vs):] + vs[:rep % len(vs)]
                for v in order:
                    r = run_workload(bins[v], fs[v], tmp)
                    per[v].append(r["cpu_s"] / r["sim_s"])
                    last[v] = r
            m = {v: med(per[v]) for v in vs}
            # callgrind for the vehicle workloads (E7's 54 s simulated would take minutes under it).
            # SPEED_CALLGRIND_FIXED=0 leaves the `fixed` variant out (a third of the callgrind time).
            cg_vs = [v for v in vs if v != "fixed" or os.environ.get("SPEED_CALLGRIND_FIXED", "1") == "1"]
            ir = {v: callgrind_ir(bins[v], fs[v], tmp) for v in cg_vs} if cg and "fixed" in fs else {}
            if name.startswith("E9"):
                for v in vs:
                    tot[v][0] += m[v] * last[v]["sim_s"]
                    tot[v][1] += last[v]["sim_s"]
                    tot_ir[v] += ir.get(v, 0.0)  # per simulated second below (÷ the simulated total)
            g = lambda d, v, f: f.format(d[v]) if v in d else "-"
            th = lambda v: (f"{last[v]['throw'][0]:.2f}" if len(last[v]["throw"]) == 1 and last[v]["throw"][0] == last[v]["throw"][0] else "-") if v in last else "-"
            sims = " / ".join("%.2f" % last[v]["sim_s"] for v in vs)
            row = (f"| {name} | {sims} | {m['base']:.3f} | {m['new']:.3f} | "
                   f"{g(m, 'fixed', '{:.3f}')} | **{m['new'] / m['base']:.2f}** | "
                   f"{'**%.2f**' % (m['fixed'] / m['base']) if 'fixed' in m else '-'} |")
            if cg and ir:
                # Per simulated second (a variant may come to rest at another time).
                ips = {v: ir[v] / last[v]["sim_s"] for v in ir}
                row += (f" {ips['base'] / 1e9:.3f} | **{ips['new'] / ips['base']:.3f}** | "
                        f"{'**%.3f**' % (ips['fixed'] / ips['base']) if 'fixed' in ips else '-'} |")
            elif cg:
                row += " - | - | - |"
            print(row + f" {th('base')} / {th('new')} / {th('fixed')} |", flush=True)
        if tot["base"][1] > 0:
            c = {v: tot[v][0] / tot[v][1] for v in VARIANTS}
            sims = " / ".join("%.2f" % tot[v][1] for v in VARIANTS)
            row = (f"| the 8 E9 members together | {sims} | {c['base']:.3f} | "
                   f"{c['new']:.3f} | {c['fixed']:.3f} | **{c['new'] / c['base']:.2f}** | **{c['fixed'] / c['base']:.2f}** |")
            if cg:
                ips = {v: tot_ir[v] / tot[v][1] for v in VARIANTS if tot_ir[v] > 0}
                row += (f" {ips['base'] / 1e9:.3f} | **{ips['new'] / ips['base']:.3f}** | "
                        f"{'**%.3f**' % (ips['fixed'] / ips['base']) if 'fixed' in ips else '-'} |")
            print(row + " |", flush=True)

        if samples > 0:
            cases = {}
            for v in ("base", "new"):
                cases[v] = os.path.join(tmp, f"case-{v}.yaml")
                like_case("scenarios/cases/crown-victoria-table4-throw.yaml", cases[v])
            if os.environ.get("SPEED_ESTIMATE_FIXED", "0") == "1":
                cases["fixed"] = os.path.join(tmp, "case-fixed.yaml")
                like_case("scenarios/cases/crown-victoria-table4-throw.yaml", cases["fixed"], "fixed")
            res = {v: [] for v in cases}
            vs = list(cases)
            for rep in range(est_reps):
                for v in vs[rep % len(vs):] + vs[:rep % len(vs)]:
                    res[v].append(run_estimate(bins[v], cases[v], samples, tmp))
            wall = {v: med([r["wall_s"] for r in res[v]]) for v in vs}
            cpu = {v: med([r["cpu_s"] for r in res[v]]) for v in vs}
            print(f"\nestimate, crown-victoria-table4-throw (human subject on both), {samples} samples, --jobs 1, {est_reps} run(s) each:")
            for v in vs:
                mline = re.search(r"^\| estimate \|.*$", res[v][-1]["md"], re.M)
                print(f"  {v}: wall {wall[v]:.1f} s (**{wall[v] / wall['base']:.2f}** of base), CPU {cpu[v]:.1f} s "
                      f"({cpu[v] / cpu['base']:.2f} of base); {mline.group(0).strip() if mline else ''}", flush=True)

        if peer_dir:
            peer(new, peer_dir, peer_py, wl[-1][1]["new"], tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def peer(new, peer_dir, py, e7_files, tmp):
    """The MuJoCo peer's equal-accuracy timer pinned to core 1 while the new binary's E7 landings run pinned
    to core 0, repeatedly until the peer is done; then the peer's accuracy at that setting (not timed)."""
    # The peer's timer (timecfg.py) takes wall time, which on a loaded shared machine counts the time the
    # pinned process waits for its core; the same tests (mjeq.TESTS, mjeq.apply of the equal-accuracy
    # setting, one mj_step call in C for 10 s simulated) timed by the thread's CPU clock as well.
    code = (
        "import time, statistics, mujoco, mjeq\n"
        "m = mjeq.apply(dict(dt='0.00025', tc='0.0005'))\n"
        "n = int(round(mjeq.T_SIM / m.opt.timestep))\n"
        "cpu, wall = [], []\n"
        "for p in mjeq.LAND_PITCHES:\n"
        "    c, w = [], []\n"
        "    d = mujoco.MjData(m)\n"
        "    for _ in range(5):\n"
        "        mjeq.TESTS[f'landing{int(p)}'](m, d)\n"
        "        t0, w0 = time.thread_time(), time.perf_counter()\n"
        "        mujoco.mj_step(m, d, nstep=n)\n"
        "        c.append(time.thread_time() - t0); w.append(time.perf_counter() - w0)\n"
        "    cpu.append(statistics.median(c)); wall.append(statistics.median(w))\n"
        "print(sum(cpu) / len(cpu), sum(wall) / len(wall), mujoco.__version__)\n"
    )
    env = dict(os.environ, PYTHONPATH=peer_dir)
    proc = subprocess.Popen(["taskset", "-c", "1", py, "-c", code],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, cwd=tmp)
    # pedimpact's own cheapest setting at the same bar, found as MuJoCo's was (a sweep over step, substeps
    # and iterations: `cargo run --release --example equal_accuracy`, docs/performance.md): the E7 file at
    # EQ_SETTING, timed alternately with the shipped file.
    eq_files = []
    for f in e7_files:
        g = os.path.join(tmp, "eq-" + os.path.basename(f))
        text = open(f).read()
        for k, v in EQ_SETTING.items():
            text, n = re.subn(rf"(?m)^(  {k}:) .*$", rf"\g<1> {v}", text)
            assert n == 1, f"{f}: no integrator.{k} line"
        open(g, "w").write(text)
        eq_files.append(g)
    ours, eq = [], []
    out = {}
    t = threading.Thread(target=lambda: out.update(o=proc.communicate()))
    t.start()
    while t.is_alive() or len(ours) < 3 or len(eq) < 3:
        for files, acc in ((e7_files, ours), (eq_files, eq)):
            s = run_workload(new, files, tmp, cpus="0")
            acc.append(dict(per10=10 * s["cpu_s"] / s["sim_s"], pen=s["pen_g"], exc=s["excess"], during=t.is_alive()))
    t.join()
    if proc.returncode != 0:
        print(f"\nMuJoCo peer: its timing failed: {out['o'][1].decode(errors='replace')[-1000:]}")
        return
    mj_cpu, mj_wall, mj_version = out["o"][0].decode().split()
    mj, mj_wall = float(mj_cpu), float(mj_wall)
    during = [o["per10"] for o in ours if o["during"]] or [o["per10"] for o in ours]
    p = med(during)
    acc = subprocess.run([py, "-c", "import mjeq; o = mjeq.run('eq', dict(dt='0.00025', tc='0.0005', notime='1'), "
                          "[f'landing{int(x)}' for x in mjeq.LAND_PITCHES]); w = o['land_worst']; "
                          "print(f\"{w['pen_g_mm']:.2f} {w['lim_deg']:.2f}\")"],
                         capture_output=True, env=env, cwd=tmp, text=True)
    macc = acc.stdout.split() if acc.returncode == 0 else ["?", "?"]
    print(f"\nMuJoCo peer (equal accuracy: dt 0.25 ms, tc 0.5 ms; taskset core 1) beside pedimpact's E7 landings (new binary, core 0),"
          f" in one run: pedimpact {p:.3f} s CPU per 10 s simulated (median of {len(during)} runs during the peer's timing),"
          f" MuJoCo {mj_version} {mj:.3f} s CPU per 10 s (wall {mj_wall:.3f} s; the mean of the four landings' medians of 5): **pedimpact/MuJoCo {p / mj:.2f}** (CPU / CPU)")
    print(f"  accuracy: pedimpact worst ground penetration {1e3 * ours[-1]['pen']:.2f} mm, worst joint-limit excess "
          f"{__import__('math').degrees(ours[-1]['exc']):.2f} deg; MuJoCo worst over the four landings {macc[0]} mm, {macc[1]} deg")
    e = med([o["per10"] for o in eq if o["during"]] or [o["per10"] for o in eq])
    setting = ", ".join(f"{k} {v}" for k, v in EQ_SETTING.items())
    print(f"  pedimpact at its own equal-accuracy setting ({setting}; the shipped file otherwise): {e:.3f} s CPU per 10 s"
          f" simulated: **pedimpact/MuJoCo {e / mj:.2f}**; accuracy: worst ground penetration {1e3 * eq[-1]['pen']:.2f} mm,"
          f" worst joint-limit excess {__import__('math').degrees(eq[-1]['exc']):.2f} deg")


if __name__ == "__main__":
    main()
