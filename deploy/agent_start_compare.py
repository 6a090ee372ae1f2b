#!/usr/bin/env python3
"""Agent start by exec vs by fork from the pre-loaded spawner, side by side.

For each mode, rounds interleaved: two lockstep simulations of case B (30
aircraft_agent processes each) through the supervisor (--agent-start
exec|fork), one timed and one whose agents' memory is sampled.
Printed per mode, medians over the rounds:
  - start CPU: the agents' own CPU clock from their start (exec, or fork) to
    their first decision, from their last log line (as atc_runtime_bench reads it);
  - peak RSS of the agents (rusage, logs/sim_0000_agents_stats.json);
  - RSS and PSS of the agents while they fly, from /proc/PID/smaps_rollup
    (sampled every 0.2 s, each agent's last sample), and the spawner's, from
    the second simulation.
PSS splits each shared page among the processes that map it: the fork row's
PSS is what an agent really adds.

--baseline BUILD adds a third row, interleaved with the others: BUILD's
supervisor exec'ing its agents (a build of an earlier revision, e.g. the one
an issue measured, made with deploy/setup.sh in a worktree of that revision;
a supervisor older than --agent-start is run without it), and a column of
ratios to it.

  deploy/agent_start_compare.py [--policy da+do] [--rounds 3] [--domain 87] [--build build] [--baseline BUILD]
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def smaps(pid):
    """Rss and Pss (kB) of a live process, or None."""
    try:
        with open(f"/proc/{pid}/smaps_rollup") as f:
            text = f.read()
    except OSError:
        return None
    rss = re.search(r"^Rss:\s+(\d+)", text, re.M)
    pss = re.search(r"^Pss:\s+(\d+)", text, re.M)
    return (int(rss.group(1)), int(pss.group(1))) if rss and pss else None


def children_of(ppid):
    """pid -> command line of the processes whose parent is ppid."""
    out = {}
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as f:
                stat = f.read()
            if int(stat[stat.rindex(")") + 2:].split()[1]) != ppid:
                continue
            with open(f"/proc/{d}/cmdline", "rb") as f:
                out[int(d)] = f.read().replace(b"\0", b" ").decode(errors="replace")
        except (OSError, ValueError):
            continue
    return out


def knows_agent_start(build):
    """Whether BUILD's supervisor has --agent-start (added with the spawner)."""
    text = subprocess.run([f"{build}/supervisor/supervisor", "--help"], capture_output=True, text=True).stdout
    return "--agent-start" in text


def run(build, mode, policy, seed, domain, out, sample):
    """One simulation. `sample`: read the agents' smaps while they fly (a
    run of its own: on this project's 2-core PVM guest, reading an agent's
    smaps_rollup while it starts added ~5 ms to its start CPU)."""
    shutil.rmtree(out, ignore_errors=True)
    cmd = [f"{build}/supervisor/supervisor", "--case", "B", "--policy", policy, "--sims", "1", "--seed", str(seed),
           "--domain", str(domain), "--sim-stats", "--quiet", "--out", out]
    if mode is not None:
        cmd += ["--agent-start", mode]
    agents, spawner = {}, []
    with open(out + ".log", "w") as log:
        p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        while sample and p.poll() is None:
            for pid, line in children_of(p.pid).items():
                m = smaps(pid)
                if m is None:
                    continue
                if "--spawner-fd" in line:
                    spawner.append(m)
                elif "--aircraft-id" in line:
                    agents[pid] = m
            time.sleep(0.2)
        p.wait()
    if p.returncode != 0:
        sys.exit(f"agent_start_compare: {' '.join(cmd)} failed ({p.returncode}), see {out}.log")
    start = []
    with open(f"{out}/logs/sim_0000_agents.log") as f:
        for line in f:
            m = re.search(r": cpu [0-9.]+ ms: ([0-9.]+) ms to the first decision", line)
            if m:
                start.append(float(m.group(1)))
    with open(f"{out}/logs/sim_0000_agents_stats.json") as f:
        peak = json.load(f)["agent_peak_rss_kb"]["median"]
    return {
        "start_ms": statistics.mean(start),
        "agents": len(start),
        "peak_rss_mb": peak / 1024,
        "rss_mb": statistics.median(r for r, _ in agents.values()) / 1024 if agents else 0,
        "pss_mb": statistics.median(p for _, p in agents.values()) / 1024 if agents else 0,
        "sampled": len(agents),
        "spawner_pss_mb": spawner[-1][1] / 1024 if spawner else 0,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--policy", default="da+do")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--domain", type=int, default=87)
    ap.add_argument("--build", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build"))
    ap.add_argument("--baseline", help="build directory of an earlier revision, run with exec as a third row")
    a = ap.parse_args()
    build = os.path.abspath(a.build)
    for b in [build] + ([os.path.abspath(a.baseline)] if a.baseline else []):
        if not os.access(f"{b}/supervisor/supervisor", os.X_OK):
            sys.exit(f"agent_start_compare: {b}/supervisor/supervisor is not an executable (build it first)")
    if a.rounds < 1:
        sys.exit("agent_start_compare: --rounds must be at least 1")
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    tmp = tempfile.mkdtemp(prefix="atc_agent_start_")
    # row name -> (build, --agent-start value or None)
    modes = {"exec": (build, "exec"), "fork": (build, "fork")}
    if a.baseline:
        base = os.path.abspath(a.baseline)
        modes["baseline"] = (base, "exec" if knows_agent_start(base) else None)
    rows = {name: [] for name in modes}
    try:
        for r in range(a.rounds):
            for name, (b, mode) in modes.items():
                timed = run(b, mode, a.policy, 1000 + r, a.domain, f"{tmp}/{name}_{r}", sample=False)
                sampled = run(b, mode, a.policy, 1000 + r, a.domain, f"{tmp}/{name}_{r}m", sample=True)
                for k in ("rss_mb", "pss_mb", "sampled", "spawner_pss_mb"):
                    timed[k] = sampled[k]
                rows[name].append(timed)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"agent start, exec vs fork: case B, {a.policy}, 30 agents, lockstep, median of {a.rounds} interleaved rounds ({cpu})")
    if a.baseline:
        print(f"baseline: {os.path.abspath(a.baseline)}, agents exec'd")
    extra = f" {'x baseline':>10}" if a.baseline else ""
    print(f"{'mode':<8} {'start CPU ms':>13} {'x exec':>7}{extra} {'peak RSS MB':>12} {'RSS MB':>8} {'PSS MB':>8} {'spawner PSS MB':>15}")
    med = lambda name, k: statistics.median(x[k] for x in rows[name])
    for name in rows:
        ratio = f" {med(name, 'start_ms') / med('baseline', 'start_ms'):10.2f}" if a.baseline else ""
        print(f"{name:<8} {med(name, 'start_ms'):13.1f} {med(name, 'start_ms') / med('exec', 'start_ms'):7.2f}{ratio} "
              f"{med(name, 'peak_rss_mb'):12.1f} {med(name, 'rss_mb'):8.1f} {med(name, 'pss_mb'):8.1f} "
              f"{med(name, 'spawner_pss_mb'):15.1f}")
    print("(start CPU = the agents' own CPU clock from exec or fork to their first decision, mean over the 30;\n"
          " RSS, PSS = /proc/PID/smaps_rollup of each agent while it flies, median; peak RSS = rusage)")


if __name__ == "__main__":
    main()
