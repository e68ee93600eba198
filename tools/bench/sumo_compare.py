#!/usr/bin/python3
"""efsim's closed loop against SUMO on the same T-junction, same densities, same step.

    /usr/bin/python3 tools/bench/sumo_compare.py [--build build] [--sumo-seconds 3600]

Builds the T-junction of worlds/t_intersection.xml for SUMO (nodes and edges
written to a temporary folder, `netconvert`), drives it with the efsim rival
routes (straight east 0.4, straight west 0.4, east->stem 0.1, west->stem 0.1)
at a flow chosen so that about 5 / 15 / 40 vehicles are on the 200 m of road,
step 0.05 s, and times `sumo` (its own "Duration" line: simulation only, the
network loading excluded). efsim's figure is bench_episode's steps/s (sim +
perception + MODIA, one core) at the same densities, measured in the same run.
Prints one line per density: efsim steps/s, SUMO steps/s, ratio efsim/SUMO,
and the mean number of vehicles SUMO had running.

Needs the Debian packages sumo and sumo-tools; SUMO_HOME defaults to
/usr/share/sumo (netconvert fails with "invalid document structure" without it).
Timings on a shared machine are noisy: run it more than once, alone.
"""
import argparse
import json
import os
import re
import resource
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

# The through road is 200 m long (x -100..100), the stem 100 m (y -100..0).
NODES = """<nodes>
  <node id="W" x="-100" y="0" type="priority"/>
  <node id="E" x="100" y="0" type="priority"/>
  <node id="S" x="0" y="-100" type="priority"/>
  <node id="C" x="0" y="0" type="unregulated"/>
</nodes>
"""
# One lane each way, 3.5 m wide. The junction is unregulated: efsim's rivals never yield
# to each other (they only follow the car ahead), nor do SUMO's here.
EDGES = """<edges>
  <edge id="WC" from="W" to="C" priority="2" numLanes="1" width="3.5" speed="27.8"/>
  <edge id="CE" from="C" to="E" priority="2" numLanes="1" width="3.5" speed="27.8"/>
  <edge id="EC" from="E" to="C" priority="2" numLanes="1" width="3.5" speed="27.8"/>
  <edge id="CW" from="C" to="W" priority="2" numLanes="1" width="3.5" speed="27.8"/>
  <edge id="SC" from="S" to="C" priority="1" numLanes="1" width="3.5" speed="27.8"/>
  <edge id="CS" from="C" to="S" priority="1" numLanes="1" width="3.5" speed="27.8"/>
</edges>
"""
# (route id, edges, weight, length in m) as in worlds/t_intersection.xml.
ROUTES = [("east_straight", "WC CE", 0.4, 200.0), ("west_straight", "EC CW", 0.4, 200.0),
          ("east_right_stem", "WC CS", 0.1, 200.0), ("west_left_stem", "EC CS", 0.1, 200.0)]
SPEED = 22.5 / 3.6  # m/s, the middle of the "normal" behaviour (20-25 km/h)
DENSITIES = [(5, "no-low-normal", "density5"), (15, "no-med-normal", "density15"), (40, "no-high-normal", "density40")]


def write_routes(path, vehicles, seconds):
    # Little's law: vehicles on the road = arrival rate x travel time.
    travel = 200.0 / SPEED
    rate = vehicles / travel  # vehicles per second, all routes
    with open(path, "w") as f:
        f.write('<routes>\n  <vType id="car" length="4.5" width="1.8" maxSpeed="%.3f" accel="2.0" decel="6.0" '
                'sigma="0.5" tau="1.5" minGap="2.0" speedDev="0.05"/>\n' % SPEED)
        for rid, edges, _, _ in ROUTES:
            f.write('  <route id="%s" edges="%s"/>\n' % (rid, edges))
        for rid, _, w, _ in ROUTES:
            f.write('  <flow id="f_%s" type="car" route="%s" begin="0" end="%d" vehsPerHour="%.3f" '
                    'departSpeed="max" departLane="best"/>\n' % (rid, rid, seconds, rate * w * 3600.0))
        f.write("</routes>\n")


def sumo_cpu(cmd, env):
    """CPU seconds (user + system) of one sumo child process, and its stdout."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    out = subprocess.run(cmd, env=env, check=True, capture_output=True, text=True).stdout
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), out


def run_sumo(work, vehicles, seconds, env):
    """SUMO's steps per CPU second and per wall second, its vehicle updates per
    CPU second, and the mean number of vehicles running once the road has filled."""
    routes = os.path.join(work, "routes_%d.rou.xml" % vehicles)
    write_routes(routes, vehicles, seconds)
    summary = os.path.join(work, "summary_%d.xml" % vehicles)
    base = ["sumo", "-n", os.path.join(work, "t.net.xml"), "-r", routes, "--step-length", "0.05",
            "--begin", "0", "--seed", "1", "--no-step-log", "true", "--no-warnings", "true",
            "--duration-log.statistics", "true"]
    # Loading the network and routes is not simulation: a one-step run measures it.
    load_cpu, _ = sumo_cpu(base + ["--end", "0.05"], env)
    cpu, out = sumo_cpu(base + ["--end", str(seconds), "--summary-output", summary], env)
    cpu = max(1e-9, cpu - load_cpu)
    m = re.search(r"Duration: ([0-9.]+)(ms|s)", out)
    u = re.search(r"UPS: ([0-9.]+)", out)
    if not m or not u:
        sys.exit("sumo_compare: no 'Duration' / 'UPS' line in sumo's output:\n" + out)
    wall = float(m.group(1)) / (1000.0 if m.group(2) == "ms" else 1.0)
    steps = seconds / 0.05
    running = [float(s.get("running")) for s in ET.parse(summary).getroot().iter("step")]
    settled = running[len(running) // 10:]  # after the road has filled
    mean = sum(settled) / max(1, len(settled))
    updates = float(u.group(1)) * wall  # SUMO's UPS is vehicle updates per wall second
    return {"steps_cpu": steps / cpu, "steps_wall": steps / wall, "ups_cpu": updates / cpu, "vehicles": mean}


def run_efsim(build, repetitions):
    bench = os.path.join(build, "bench_episode")
    cmd = [bench, "--benchmark_filter=BM_Episode/density(5|15|40)$", "--benchmark_format=json",
           "--benchmark_repetitions=%d" % repetitions, "--benchmark_report_aggregates_only=true"]
    data = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") == "median" or (repetitions == 1 and "aggregate_name" not in b):
            # Google Benchmark's rate counters divide by CPU time: steps per
            # CPU second, the figure to read on a shared machine.
            name = b["run_name"].split("/")[-1]
            out[name] = b["steps_per_s"]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build", help="efsim build folder (has bench_episode)")
    ap.add_argument("--sumo-seconds", type=int, default=3600, help="simulated seconds per SUMO run")
    ap.add_argument("--repetitions", type=int, default=3, help="bench_episode repetitions (median)")
    a = ap.parse_args()
    env = dict(os.environ)
    env.setdefault("SUMO_HOME", "/usr/share/sumo")
    with tempfile.TemporaryDirectory(prefix="efsim_sumo_") as work:
        with open(os.path.join(work, "t.nod.xml"), "w") as f:
            f.write(NODES)
        with open(os.path.join(work, "t.edg.xml"), "w") as f:
            f.write(EDGES)
        subprocess.run(["netconvert", "-n", os.path.join(work, "t.nod.xml"), "-e", os.path.join(work, "t.edg.xml"),
                        "-o", os.path.join(work, "t.net.xml"), "--no-turnarounds", "true"],
                       env=env, check=True, capture_output=True)
        efsim = run_efsim(a.build, a.repetitions)
        print("steps/s = whole-world steps of 0.05 s per CPU second (one core); efsim: sim + perception + MODIA")
        print("density  efsim steps/s  SUMO steps/s  ratio  | SUMO steps/s wall  SUMO vehicles  SUMO veh-updates/s  "
              "efsim veh-updates/s  ratio")
        for vehicles, _, name in DENSITIES:
            r = run_sumo(work, vehicles, a.sumo_seconds, env)
            e = efsim[name]
            # efsim moves `vehicles` rivals (its density) plus the ego every step.
            eu = e * (vehicles + 1)
            print("%7d  %13.0f  %12.0f  %5.2f  | %17.0f  %13.1f  %18.0f  %19.0f  %5.2f" %
                  (vehicles, e, r["steps_cpu"], e / r["steps_cpu"], r["steps_wall"], r["vehicles"], r["ups_cpu"],
                   eu, eu / r["ups_cpu"]))
    try:
        load = open("/proc/loadavg").read().split()[:3]
        print("load average during the run: " + " ".join(load))
    except OSError:
        pass


if __name__ == "__main__":
    main()
